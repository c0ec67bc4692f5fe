#include "Tools/BenchFocus.hpp"

#include "Asset/LightFieldLoader.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Render/Evaluation.hpp"
#include "Tools/ParetoFront.hpp"

#if LF_TOOLS_GPU_BACKEND
#include "Render/GpuRenderer.hpp"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

namespace lf::tools {

namespace {

// Dispatches of synthesis and of the copy behind each render-from-map median: each takes milliseconds,
// so many samples cost nothing and steady the ratio on a shared machine.
constexpr int kMapCostSamples = 15;

struct LoadedDataset {
    std::string folder;
    LightField lightField;
};

const BenchConfig& mapSourceConfig(const std::vector<BenchConfig>& configs) {
    for (const BenchConfig& config : configs) {
        if (config.name == "default") {
            return config;
        }
    }
    return configs.front();
}

// The 1-minute load average, logged beside the timings: lavapipe's times on a shared machine follow it.
double loadAverage() {
#if defined(__unix__) || defined(__APPLE__)
    double load = 0.0;
    if (getloadavg(&load, 1) == 1) {
        return load;
    }
#endif
    return std::nan("");
}

// Linear interpolation between the order statistics (q = 0.5 is the median).
double quantile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const double at = q * double(values.size() - 1);
    const std::size_t below = std::size_t(std::floor(at));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (at - double(below)) * (values[above] - values[below]);
}

// Every configuration on one renderer, after a warm-up. Loops run repeat, target, configuration (innermost),
// so a slow spell of a shared machine falls on every configuration alike rather than on whichever ran then;
// round i starts at configuration i (mod their count), so none always runs first or last in its round
// (a drift within rounds would otherwise favour the same configurations every round).
std::vector<BenchRow> measureConfigs(const LoadedDataset& dataset, int stride, Renderer& renderer,
                                     const std::vector<BenchConfig>& configs, int repeats,
                                     double secondsLimit, const ProgressCallback& step) {
    const std::vector<EvaluationTarget> targets = strideTargets(dataset.lightField.grid, stride);
    std::vector<FocusSettings> settings;
    std::vector<BenchRow> rows(configs.size());
    for (std::size_t c = 0; c < configs.size(); ++c) {
        settings.push_back(settingsForSubGrid(configs[c].settings, stride));
        validate(settings.back());
        rows[c].config = configs[c].name;
        rows[c].spec = configs[c].spec;
        rows[c].dataset = dataset.folder;
        rows[c].stride = stride;
        rows[c].targets = int(targets.size());
    }
    // One untimed render of every configuration first: the renderer's one-off work (uploads, the
    // automatic range, pipelines built on a variant's first use) would otherwise fall on whichever
    // configuration runs first.
    for (std::size_t c = 0; c < configs.size(); ++c) {
        evaluateTarget(dataset.lightField, stride, targets.front(), renderer, settings[c]);
    }
    std::size_t round = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int repeat = 0; repeat < repeats; ++repeat) {
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        if (repeat > 0 && secondsLimit > 0.0 && elapsed.count() >= secondsLimit) {
            break;
        }
        for (const EvaluationTarget& target : targets) {
            const double load = loadAverage();
            for (std::size_t i = 0; i < configs.size(); ++i) {
                const std::size_t c = (round + i) % configs.size();
                const TargetResult result =
                    evaluateTarget(dataset.lightField, stride, target, renderer, settings[c]);
                rows[c].gpuMsSamples.push_back(result.timings.totalMs());
                rows[c].cpuMsSamples.push_back(result.renderCpuMs);
                rows[c].loadSamples.push_back(load);
                if (repeat == 0) { // renders are deterministic: quality from the first repeat
                    rows[c].meanPsnr += result.psnr / double(targets.size());
                    rows[c].meanSsim += result.ssim / double(targets.size());
                }
                step(1, 0);
            }
            ++round;
        }
    }
    for (BenchRow& row : rows) {
        row.gpuMsMedian = median(row.gpuMsSamples);
        row.gpuMsQ1 = quantile(row.gpuMsSamples, 0.25);
        row.gpuMsQ3 = quantile(row.gpuMsSamples, 0.75);
        row.cpuMsMedian = median(row.cpuMsSamples);
        row.cpuMsQ1 = quantile(row.cpuMsSamples, 0.25);
        row.cpuMsQ3 = quantile(row.cpuMsSamples, 0.75);
    }
    return rows;
}

#if LF_TOOLS_GPU_BACKEND
MapRenderCost measureMapRender(const LoadedDataset& dataset, int stride, GpuRenderer& renderer,
                               const BenchConfig& config, int repeats) {
    const EvaluationTarget first = strideTargets(dataset.lightField.grid, stride).front();
    const NovelView at{float(first.column) / float(stride), float(first.row) / float(stride)};
    const ImageF map = renderer.render(at, settingsForSubGrid(config.settings, stride)).focusMap;
    std::vector<double> synthesis;
    std::vector<double> copy;
    for (int repeat = 0; repeat < std::max(repeats, kMapCostSamples); ++repeat) {
        renderer.synthesise(at, map);
        synthesis.push_back(renderer.lastSynthesisMs());
        copy.push_back(renderer.singleTextureCopyMs());
    }
    MapRenderCost cost;
    cost.config = config.name;
    cost.synthesisMs = median(std::move(synthesis));
    cost.copyMs = median(std::move(copy));
    cost.fetchesPerPixel = GpuRenderer::synthesisFetchesPerPixel(map.width == renderer.grid().width &&
                                                                 map.height == renderer.grid().height);
    cost.copyFetchesPerPixel = GpuRenderer::singleTextureCopyFetchesPerPixel;
    return cost;
}
#endif

// The median over rounds of baseline / row within a round; 0 where the two are not the same rounds.
double pairedSpeedup(const std::vector<double>& baseline, const std::vector<double>& row) {
    std::vector<double> paired;
    if (row.size() == baseline.size()) {
        for (std::size_t s = 0; s < row.size(); ++s) {
            if (row[s] > 0.0) {
                paired.push_back(baseline[s] / row[s]);
            }
        }
    }
    return paired.empty() ? 0.0 : median(std::move(paired));
}

} // namespace

void compareWithinGroups(std::vector<BenchRow>& rows, const std::string& baselineName, CostMeasure front) {
    for (std::size_t begin = 0; begin < rows.size();) {
        std::size_t end = begin;
        while (end < rows.size() && rows[end].dataset == rows[begin].dataset &&
               rows[end].stride == rows[begin].stride) {
            ++end;
        }
        const auto baseline = std::find_if(rows.begin() + long(begin), rows.begin() + long(end),
                                           [&](const BenchRow& r) { return r.config == baselineName; });
        if (baseline == rows.begin() + long(end)) {
            fail(Errc::InvalidArgument, "benchmark group ", rows[begin].dataset, " stride ",
                 rows[begin].stride, " has no '", baselineName, "' configuration to compare with");
        }
        std::vector<CostQuality> gpuPoints;
        std::vector<CostQuality> cpuPoints;
        for (std::size_t i = begin; i < end; ++i) {
            BenchRow& row = rows[i];
            row.speedupVsBaseline = row.gpuMsMedian > 0.0 ? baseline->gpuMsMedian / row.gpuMsMedian : 0.0;
            row.pairedSpeedupVsBaseline = pairedSpeedup(baseline->gpuMsSamples, row.gpuMsSamples);
            row.pairedCpuSpeedupVsBaseline = pairedSpeedup(baseline->cpuMsSamples, row.cpuMsSamples);
            row.psnrChangeVsBaselinePct = (row.meanPsnr / baseline->meanPsnr - 1.0) * 100.0;
            gpuPoints.push_back({row.gpuMsMedian, row.meanPsnr});
            cpuPoints.push_back({row.cpuMsSamples.empty() ? std::nan("") : row.cpuMsMedian, row.meanPsnr});
        }
        const std::vector<bool> gpuFront = paretoFront(gpuPoints);
        const std::vector<bool> cpuFront = paretoFront(cpuPoints);
        for (std::size_t i = begin; i < end; ++i) {
            rows[i].onGpuFront = gpuFront[i - begin];
            rows[i].onCpuFront = cpuFront[i - begin];
            rows[i].onParetoFront = front == CostMeasure::CpuTime ? rows[i].onCpuFront : rows[i].onGpuFront;
        }
        begin = end;
    }
}

BenchOutcome runFocusBenchmark(const BenchPlan& plan, const ProgressCallback& progress) {
#if LF_TOOLS_GPU_BACKEND
    if (plan.configs.empty() || plan.datasets.empty() || plan.strides.empty() || plan.repeats < 1) {
        fail(Errc::InvalidArgument,
             "a benchmark needs at least one configuration, dataset, stride and repeat");
    }
    std::vector<LoadedDataset> datasets;
    int total = 0;
    for (const std::string& folder : plan.datasets) {
        datasets.push_back({folder, loadLightField(folder)});
        for (const int stride : plan.strides) {
            total += int(strideTargets(datasets.back().lightField.grid, stride).size()) *
                     int(plan.configs.size()) * plan.repeats;
        }
    }
    RendererBackend backend(Backend::Gpu, plan.device);
    BenchOutcome outcome;
    outcome.deviceName = backend.deviceName();
    int done = 0;
    if (progress) {
        progress(0, total);
    }
    const ProgressCallback step = [&](int finished, int) {
        done += finished;
        if (progress) {
            progress(done, total);
        }
    };
    const BenchConfig& mapSource = mapSourceConfig(plan.configs);
    for (const LoadedDataset& dataset : datasets) {
        for (const int stride : plan.strides) {
            const LightField inputs = subGrid(dataset.lightField, stride);
            const std::unique_ptr<Renderer> renderer = backend.create(inputs);
            const std::size_t first = outcome.rows.size();
            for (BenchRow& row : measureConfigs(dataset, stride, *renderer, plan.configs, plan.repeats,
                                                plan.secondsPerGroup, step)) {
                outcome.rows.push_back(std::move(row));
            }
            auto& gpuRenderer = dynamic_cast<GpuRenderer&>(*renderer);
            const MapRenderCost cost =
                measureMapRender(dataset, stride, gpuRenderer, mapSource, plan.repeats);
            for (std::size_t i = first; i < outcome.rows.size(); ++i) {
                if (outcome.rows[i].config == mapSource.name) {
                    outcome.rows[i].fromMap = cost;
                }
            }
        }
    }
    outcome.frontCost = plan.frontCost != CostMeasure::Auto ? plan.frontCost
                        : backend.isCpuDevice()             ? CostMeasure::CpuTime
                                                            : CostMeasure::GpuTime;
    compareWithinGroups(outcome.rows, plan.baseline, outcome.frontCost);
    outcome.baseline = plan.baseline;
    return outcome;
#else
    (void)plan;
    (void)progress;
    fail(Errc::Unsupported, "this build has no GPU renderer; 'lightfield bench focus' measures GPU time");
#endif
}

} // namespace lf::tools
