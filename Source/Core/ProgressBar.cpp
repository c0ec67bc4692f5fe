#include "Core/ProgressBar.hpp"

#include <cstdio>
#include <unistd.h>

namespace lf {

namespace {
constexpr auto kQuietTime = std::chrono::seconds(1);
constexpr int kBarWidth = 30;
} // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()),
      terminal_(isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
    if (drawn_ && terminal_) {
        std::fputc('\n', stderr);
    }
}

void ProgressBar::update(int done, int total) {
    if (total <= 0 || std::chrono::steady_clock::now() - start_ < kQuietTime) {
        return;
    }
    const int percent = int(100LL * done / total);
    if (terminal_) {
        if (percent == lastPercent_) {
            return;
        }
        const int filled = kBarWidth * percent / 100;
        std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(),
                     std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(kBarWidth - filled), ' ').c_str(), percent);
    } else {
        if (percent / 10 == lastPercent_ / 10) {
            return;
        }
        std::fprintf(stderr, "%s: %d%%\n", label_.c_str(), percent);
    }
    std::fflush(stderr);
    lastPercent_ = percent;
    drawn_ = true;
}

} // namespace lf
