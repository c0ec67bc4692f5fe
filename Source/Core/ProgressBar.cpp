#include "Core/ProgressBar.hpp"

#include <cstdio>
#include <unistd.h>

namespace lf {

namespace {
constexpr auto kQuietTime = std::chrono::seconds(1);
constexpr auto kRedrawTime = std::chrono::milliseconds(250); // the rate and time left move between percents
constexpr int kBarWidth = 30;

std::string duration(double seconds) {
    char text[32];
    if (seconds < 90.0) {
        std::snprintf(text, sizeof text, "%.0f s", seconds);
    } else if (seconds < 5400.0) {
        std::snprintf(text, sizeof text, "%.0f min %02.0f s", double(int(seconds) / 60),
                      double(int(seconds) % 60));
    } else {
        std::snprintf(text, sizeof text, "%.1f h", seconds / 3600.0);
    }
    return text;
}
} // namespace

ProgressBar::ProgressBar(std::string label, ProgressStyle style)
    : label_(std::move(label)), style_(std::move(style)), start_(std::chrono::steady_clock::now()),
      terminal_(isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
    if (drawn_ && terminal_) {
        std::fputc('\n', stderr);
    }
}

double ProgressBar::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::update(int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    if (total <= 0 || now - start_ < kQuietTime) {
        return;
    }
    const int percent = int(100LL * done / total);
    if (terminal_) {
        if (percent == lastPercent_ && (style_.unit.empty() || now - lastDraw_ < kRedrawTime)) {
            return;
        }
        const int filled = kBarWidth * percent / 100;
        std::string counts;
        if (!style_.unit.empty()) {
            const double rate = double(done) / seconds();
            char text[160];
            std::snprintf(text, sizeof text, " %d/%d %s, %.1f %s/s", done, total, style_.unit.c_str(), rate,
                          style_.unit.c_str());
            counts = text;
            if (rate > 0.0 && done < total) {
                counts += ", " + duration(double(total - done) / rate) + " left";
            }
        }
        // Pad, so a shorter line overwrites all of the one before.
        std::fprintf(stderr, "\r%s [%s%s] %3d%%%s    ", label_.c_str(),
                     std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(kBarWidth - filled), ' ').c_str(), percent, counts.c_str());
        lastDraw_ = now;
    } else {
        if (!style_.logLines || percent / 10 == lastPercent_ / 10) {
            return;
        }
        std::fprintf(stderr, "%s: %d%%\n", label_.c_str(), percent);
    }
    std::fflush(stderr);
    lastPercent_ = percent;
    drawn_ = true;
}

} // namespace lf
