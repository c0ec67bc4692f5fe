#pragma once
// Per-stage frame timings of the host: each stage's milliseconds per frame, summarised at the end as a table
// (mean, median, 95th percentile, max) and optionally as JSON. The frame total sums the stages that do
// not overlap.
#include <filesystem>
#include <string>
#include <vector>

namespace lf::host {

struct StageSpec {
    std::string name;
    bool inFrameTotal = true; // false for a stage measured inside another (GPU time inside submit+wait)
};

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
