#pragma once
// Per-stage frame timings of the host: each stage's milliseconds per frame, summarised at the end as a table
// (mean, median, 95th percentile, max) and optionally as JSON. The frame total sums the stages that do
// not overlap.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace lf::host {

struct StageSpec {
    std::string name;
    bool inFrameTotal = true; // false for a stage measured inside another (GPU time inside submit+wait)
};

// Milliseconds from `start` to now: a stage's time.
inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The animation time of frame `frame` of `frames` spread evenly over [0, duration] (0 for one frame).
inline float frameTime(int frame, int frames, float duration) {
    return frames > 1 ? duration * float(frame) / float(frames - 1) : 0.0f;
}

class FrameTimings {
public:
    explicit FrameTimings(std::vector<StageSpec> stages);
    // Milliseconds of `stage` (an index into the constructor's list) in the current frame.
    void add(std::size_t stage, double milliseconds);
    void endFrame();
    int frames() const { return int(rows_.size()); }

    std::string table() const;
    void writeJson(const std::filesystem::path& file) const;

private:
    std::vector<StageSpec> stages_;
    std::vector<double> current_;
    std::vector<std::vector<double>> rows_;
};

} // namespace lf::host
