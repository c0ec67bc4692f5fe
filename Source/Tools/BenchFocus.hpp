#pragma once
// `lightfield bench focus` as a library function: every configuration over every dataset and stride with
// the stride-k protocol (Render/Evaluation.hpp), GPU time from the renderer's timestamp queries, the
// ratios to the baseline configuration of the same run, the Pareto front of each dataset and stride, and
// the cost of rendering from a given focus map against a single-texture copy. Beside the GPU time, each
// render's process CPU time (Core/CpuTime.hpp): on lavapipe, the CPU device, that is the render's work, and
// other processes on a shared machine move it far less than the timestamps' wall-clock span, so it decides
// the Pareto front there (docs/cli.md "bench focus").
#include "Core/Progress.hpp"
#include "Tools/BenchConfig.hpp"
#include "Tools/RendererBackend.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lf::tools {

// Synthesis alone from a focus map computed by `config` (the default configuration when it is in the
// set, else the first), timed against copy_texture.comp on the same device in the same run.
struct MapRenderCost {
    std::string config;
    double synthesisMs = 0.0; // median over repeats
    double copyMs = 0.0;      // median over repeats
    int fetchesPerPixel = 0;  // GpuRenderer::synthesisFetchesPerPixel
    int copyFetchesPerPixel = 1;
};

// What the Pareto front weighs quality against. Auto: CPU time on a CPU device (lavapipe runs in this
// process), GPU time on any other (where the process' CPU time is only the host's recording and waiting).
enum class CostMeasure { Auto, GpuTime, CpuTime };

struct BenchRow {
    std::string config;
    std::string spec;
    std::string dataset;
    int stride = 0;
    int targets = 0;
    double meanPsnr = 0.0; // dB, of the first repeat (renders are deterministic)
    double meanSsim = 0.0;
    // Median over every render (targets x repeats) of the sum of the renderer's timestamp-query pass times.
    double gpuMsMedian = 0.0;
    double gpuMsQ1 = 0.0; // quartiles of the same renders: the spread a shared machine adds
    double gpuMsQ3 = 0.0;
    // Every timed render in run order, one per round (a target of a repeat); round i of every row of a
    // group ran within the same minute, so ratios of samples of one round are free of the machine's drift.
    std::vector<double> gpuMsSamples;
    std::vector<double> loadSamples; // the 1-minute load average as each round began (NaN where unknown)
    // The process' CPU time over each of the same renders (every thread: lavapipe's too), its median and
    // quartiles.
    std::vector<double> cpuMsSamples;
    double cpuMsMedian = 0.0;
    double cpuMsQ1 = 0.0;
    double cpuMsQ3 = 0.0;
    double speedupVsBaseline = 0.0;          // baseline ms / this ms (GPU time)
    double pairedSpeedupVsBaseline = 0.0;    // median over rounds of baseline ms / this ms in the same round
    double pairedCpuSpeedupVsBaseline = 0.0; // the same with CPU time
    double psnrChangeVsBaselinePct = 0.0;    // (this / baseline - 1) x 100
    bool onGpuFront = false;                 // on the Pareto front of PSNR against median GPU time
    bool onCpuFront = false;                 // ... against median CPU time
    bool onParetoFront = false;              // on the front the outcome's CostMeasure chose
    std::optional<MapRenderCost> fromMap;    // on the row of the configuration whose map was used
};

struct BenchPlan {
    std::vector<std::string> datasets;
    std::vector<int> strides;
    std::vector<BenchConfig> configs;     // includes `baseline`
    std::string baseline = kBaselineName; // the configuration every ratio is against
    int repeats = 3;
    // Per dataset and stride: start no further repeat once the timed repeats have taken this long (0: no
    // limit); every configuration keeps the same rounds, so a slot on a shared machine is never overrun.
    double secondsPerGroup = 0.0;
    CostMeasure frontCost = CostMeasure::Auto;
    DeviceChoice device = DeviceChoice::Auto;
};

struct BenchOutcome {
    std::string deviceName;
    std::string baseline = kBaselineName;
    CostMeasure frontCost = CostMeasure::GpuTime; // resolved: GpuTime or CpuTime
    std::vector<BenchRow> rows; // dataset by dataset, stride by stride, configurations in plan order
};

// `progress` counts renders (all configurations, targets and repeats). Throws lf::Error for a dataset that
// does not load or a stride too large for it, before any rendering.
BenchOutcome runFocusBenchmark(const BenchPlan& plan, const ProgressCallback& progress = {});

// Fills speedupVsBaseline, the paired speedups (0 where the rows' samples are not paired),
// psnrChangeVsBaselinePct and the fronts within each (dataset, stride) group; onParetoFront is the front of
// `front` (GpuTime or CpuTime). Throws lf::Error when a group has no row named `baseline`.
void compareWithinGroups(std::vector<BenchRow>& rows, const std::string& baseline = kBaselineName,
                         CostMeasure front = CostMeasure::GpuTime);

} // namespace lf::tools
