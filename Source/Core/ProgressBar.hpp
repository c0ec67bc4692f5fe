#pragma once
// Progress on stderr for work that takes more than about a second. Nothing is drawn before the first
// second has passed, so quick runs (and the tests) see clean output. On a terminal it redraws one line
// ("loading [#######      ] 58%"; with a unit, "encoding [####     ] 41% 300/729 views, 18.2 views/s,
// 24 s left"); otherwise (a log file) it prints a line every 10 %, or nothing when the caller prints its own
// summary (ProgressStyle::logLines off: a cook's one-line summary).
#include "Core/Progress.hpp"

#include <chrono>
#include <string>

namespace lf {

struct ProgressStyle {
    std::string unit;     // "views": show the count, the rate and the time left on a terminal
    bool logLines = true; // not a terminal: a line every 10 % (off: nothing)
};

class ProgressBar {
public:
    explicit ProgressBar(std::string label, ProgressStyle style = {});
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
    double seconds() const; // since the bar was made

private:
    std::string label_;
    ProgressStyle style_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastDraw_;
    bool terminal_ = false;
    bool drawn_ = false;
    int lastPercent_ = -1;
};

} // namespace lf
