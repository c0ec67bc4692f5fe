#pragma once
// Progress on stderr for work that takes more than about a second. Nothing is drawn before the first
// second has passed, so quick runs (and the tests) see clean output. On a terminal it redraws one line
// ("loading [#######      ] 58%"); otherwise (a log file) it prints a line every 10 %.
#include "Core/Progress.hpp"

#include <chrono>
#include <string>

namespace lf {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar(); // ends the line when one was drawn
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void update(int done, int total);
    // A callback for library functions; the bar must outlive it.
    ProgressCallback callback() {
        return [this](int done, int total) {
            update(done, total);
        };
    }

private:
    std::string label_;
    std::chrono::steady_clock::time_point start_;
    bool terminal_ = false;
    bool drawn_ = false;
    int lastPercent_ = -1;
};

} // namespace lf
