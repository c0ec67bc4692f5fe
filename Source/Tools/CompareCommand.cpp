// lightfield compare: the GPU renderer against the CPU reference on one dataset, per view: how far the
// novel views and focus maps are apart, measured against the stated GPU-vs-CPU tolerance
// (Render/BackendComparison.hpp), and how long each backend takes.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/ProgressBar.hpp"
#include "Render/BackendComparison.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Render/FocusRangeEstimate.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ReportFields.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace lf::tools {

namespace {

struct CompareArguments {
    std::string dataset;
    std::vector<NovelView> views;
    int repeat = 3;
    std::optional<std::string> json;
    LoadOptions load;
    FocusSettings focus;
    DeviceChoice device = DeviceChoice::Auto;
};

Command declare(CompareArguments& a) {
    Command command(
        "lightfield compare", "the GPU renderer against the CPU reference",
        "Renders each view with both the GPU renderer and the CPU reference and reports how far\n"
        "they are apart (colour, PSNR, focus-map texels beyond 1 and 3 hypothesis steps) against\n"
        "the stated GPU-vs-CPU tolerance, and the median time of each. Exit status 0 whether or\n"
        "not the results are within tolerance.");
    addDatasetArgument(command, a.dataset);
    addViewOption(command, a.views,
                  "grid position, column then row (default: the centre of the grid's central cell)");
    command.integer("repeat", "N", a.repeat, {1, 100}, "renders per view and backend for the median times")
        .outputFile("json", a.json, "also write the results as JSON (fields in docs/cli.md)");
    addDatasetOptions(command, a.load);
    addFocusOptions(command, a.focus);
    addDeviceOption(command.section("backend"), a.device);
    return command;
}

// The centre of the central cell: (1.5, 1.5) on a 5 x 5 grid, (0.5, 0.5) on 3 x 3, (1.5, 0.5) on 4 x 3.
NovelView defaultView(const GridMetadata& grid) {
    const CentralCell centre = centralCell(grid);
    return {centre.column, centre.row};
}

struct ViewComparison {
    NovelView view;
    BackendDifference difference;
    double gpuMs = 0.0; // median GPU timestamp total
    double cpuMs = 0.0; // median CPU wall time
    bool withinTolerance = false;

    // +infinity when the GPU reported no time (a device without timestamp queries).
    double cpuOverGpu() const {
        return gpuMs > 0.0 ? cpuMs / gpuMs : std::numeric_limits<double>::infinity();
    }
};

std::string viewTable(const ViewComparison& c, int repeat) {
    const BackendTolerance& t = kBackendTolerance;
    const BackendDifference& d = c.difference;
    char ratio[48] = "         n/a (no GPU timestamps)";
    if (std::isfinite(c.cpuOverGpu())) {
        std::snprintf(ratio, sizeof(ratio), "%12.2f x", c.cpuOverGpu());
    }
    const std::string limitPsnr = formatNumber(float(t.minPsnrDb));
    const std::string limitOne = formatNumber(float(100.0 * t.maxBeyondOneStep));
    const std::string limitThree = formatNumber(float(100.0 * t.maxBeyondThreeSteps));
    char text[1024];
    std::snprintf(text, sizeof(text),
                  "view %s,%s\n"
                  "  max abs colour difference    %12.3f / 255\n"
                  "  PSNR between views           %12s dB    limit: above %s dB\n"
                  "  focus texels beyond 1 step   %12.3f %%     limit: at most %s %%\n"
                  "  focus texels beyond 3 steps  %12.3f %%     limit: at most %s %%\n"
                  "  gpu time (timestamps)        %12.3f ms    median of %d\n"
                  "  cpu time (wall clock)        %12.3f ms    median of %d\n"
                  "  cpu / gpu                    %s\n"
                  "  %s\n",
                  formatNumber(c.view.column).c_str(), formatNumber(c.view.row).c_str(),
                  255.0 * d.maxAbsColour, decibels(d.psnrDb).c_str(), limitPsnr.c_str(),
                  100.0 * d.beyondOneStep, limitOne.c_str(), 100.0 * d.beyondThreeSteps, limitThree.c_str(),
                  c.gpuMs, repeat, c.cpuMs, repeat, ratio,
                  c.withinTolerance ? "within tolerance" : "OUTSIDE tolerance");
    return text;
}

nlohmann::json comparisonJson(const std::string& dataset, const std::string& gpuDevice,
                              const std::string& cpuDevice, const FocusSettings& settings, int repeat,
                              const std::vector<ViewComparison>& comparisons, bool within) {
    nlohmann::json views = nlohmann::json::array();
    for (const ViewComparison& c : comparisons) {
        views.push_back({
            {"column", c.view.column},
            {"row", c.view.row},
            {"max_abs_diff_255", 255.0 * c.difference.maxAbsColour},
            {"psnr_between_db", finiteOrNull(c.difference.psnrDb)},
            {"beyond_1_step", c.difference.beyondOneStep},
            {"beyond_3_steps", c.difference.beyondThreeSteps},
            {"gpu_ms_median", c.gpuMs},
            {"cpu_ms_median", c.cpuMs},
            {"cpu_over_gpu", finiteOrNull(c.cpuOverGpu())},
            {"within_tolerance", c.withinTolerance},
        });
    }
    const BackendTolerance& t = kBackendTolerance;
    return {
        {"dataset", dataset},
        {"device", gpuDevice},
        {"cpu_device", cpuDevice},
        {"settings", settingsJson(settings)},
        {"repeat", repeat},
        {"tolerance",
         {{"max_beyond_1_step", t.maxBeyondOneStep},
          {"max_beyond_3_steps", t.maxBeyondThreeSteps},
          {"min_psnr_db", t.minPsnrDb}}},
        {"views", views},
        {"within_tolerance", within},
    };
}

int run(const CompareArguments& a) {
    const FocusSettings& settings = a.focus;
    const int repeat = a.repeat;
    const std::string& dataset = a.dataset;
    const LightField lightField = loadDataset(dataset, a.load);
    std::vector<NovelView> views = a.views;
    if (views.empty()) {
        views.push_back(defaultView(lightField.grid));
    }
    for (const NovelView& view : views) {
        requireInsideGrid(view, lightField.grid);
    }

    RendererBackend gpuBackend(Backend::Gpu, a.device);
    RendererBackend cpuBackend(Backend::Cpu, a.device);
    const std::unique_ptr<Renderer> gpu = gpuBackend.create(lightField);
    const std::unique_ptr<Renderer> cpu = cpuBackend.create(lightField);
    std::printf("%s: %d x %d views of %d x %d px, method %s, %d hypotheses\n", dataset.c_str(),
                lightField.grid.columns, lightField.grid.rows, lightField.grid.width, lightField.grid.height,
                std::string(optionName(settings.method)).c_str(), settings.hypotheses);
    std::printf("gpu: %s\ncpu: %s\n", gpuBackend.deviceName().c_str(), cpuBackend.deviceName().c_str());

    std::vector<ViewComparison> comparisons;
    bool within = true;
    {
        ProgressBar bar("comparing");
        const int total = int(views.size()) * repeat * 2;
        int done = 0;
        for (const NovelView& view : views) {
            // The differences come from the first render of each backend; every render counts for the times.
            RenderResult gpuResult, cpuResult;
            std::vector<double> gpuMs, cpuMs;
            for (int i = 0; i < repeat; ++i) {
                RenderResult result = gpu->render(view, settings);
                gpuMs.push_back(result.timings.totalMs());
                if (i == 0) {
                    gpuResult = std::move(result);
                }
                bar.update(++done, total);
            }
            for (int i = 0; i < repeat; ++i) {
                const auto start = std::chrono::steady_clock::now();
                RenderResult result = cpu->render(view, settings);
                cpuMs.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                        .count());
                if (i == 0) {
                    cpuResult = std::move(result);
                }
                bar.update(++done, total);
            }
            ViewComparison c;
            c.view = view;
            c.difference = compareRenders(gpuResult, cpuResult, settings);
            c.gpuMs = median(gpuMs);
            c.cpuMs = median(cpuMs);
            c.withinTolerance = withinTolerance(c.difference);
            within = within && c.withinTolerance;
            comparisons.push_back(c);
        }
    }
    for (const ViewComparison& c : comparisons) {
        std::fputs(viewTable(c, repeat).c_str(), stdout);
    }
    std::printf("verdict: %s (%zu view%s against the GPU-vs-CPU tolerance)\n",
                within ? "within tolerance" : "OUTSIDE tolerance", comparisons.size(),
                comparisons.size() == 1 ? "" : "s");
    if (a.json) {
        writeTextFileAtomically(*a.json,
                                comparisonJson(dataset, gpuBackend.deviceName(), cpuBackend.deviceName(),
                                               settings, repeat, comparisons, within)
                                        .dump(2) +
                                    "\n");
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> compareCommand() {
    return std::make_unique<cli::DeclaredCommand<CompareArguments>>(declare, run);
}

} // namespace lf::tools
