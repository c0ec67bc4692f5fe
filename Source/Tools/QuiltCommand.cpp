// lightfield quilt: the views of a multi-view 3D display rendered from a light field and tiled into a quilt
// (docs/display.md), the zero-parallax plane given or chosen automatically, and optionally the panel image
// of a lenticular calibration; or, along a camera path (Display/QuiltPath.hpp), an MP4 of quilts. A shell
// around Display/QuiltMaker.hpp.
#include "Codec/VideoFileWriter.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/ProgressBar.hpp"
#include "Display/QuiltMaker.hpp"
#include "Display/QuiltPath.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/DisplayOptions.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>

namespace lf::tools {

namespace {

using namespace std::string_view_literals;

constexpr std::array kFits{std::pair{display::TileFit::Letterbox, "letterbox"sv},
                           std::pair{display::TileFit::Crop, "crop"sv}};
constexpr std::array kAutofocusMethods{std::pair{display::AutofocusMethod::Ghost, "ghost"sv},
                                       std::pair{display::AutofocusMethod::GhostCentre, "ghost-centre"sv},
                                       std::pair{display::AutofocusMethod::EdgeEnergy, "edges"sv}};
// Far beyond any light field's disparities (px per column step); they only keep typos finite.
constexpr double kMaxDisparity = 1000.0;

bool isVideo(const std::filesystem::path& out) {
    return out.extension() == ".mp4";
}

struct QuiltArguments {
    std::string dataset;
    std::string out;
    LoadOptions load;
    LayoutOptions layout;
    std::optional<double> cone;
    float baseline = 1.0f;
    std::optional<float> row;
    display::TileFit fit = display::TileFit::Letterbox;
    std::optional<float> focus;
    std::vector<display::AutofocusMethod> autofocus{display::AutofocusMethod::Ghost};
    int autofocusHypotheses = 32;
    std::optional<std::pair<float, float>> autofocusRange;
    int repeats = 1;
    bool depthOfField = false;
    int depthOfFieldTaps = 8;
    std::optional<std::string> calibration;
    std::optional<std::string> lenticular;
    display::QuiltPath path;
    int fps = 24;
    FocusSettings focusSettings;
    BackendChoice backend;
};

Command declare(QuiltArguments& a) {
    Command command(
        "lightfield quilt", "the views of a 3D display tiled into a quilt",
        "Renders the N views of a multi-view display along a row of the grid with the per-pixel\n"
        "renderer (novel views, all in focus), shifts them to a zero-parallax plane (--focus, or\n"
        "chosen by --autofocus) and tiles them into a quilt in the Looking Glass convention\n"
        "(tile 0 bottom-left shows the leftmost view). The file name gets the _qs{C}x{R}a{aspect}\n"
        "suffix. Prints the chosen plane, its Eq. 4.14 ghost width and the time of each method.");
    addDatasetArgument(command, a.dataset);
    command.outputFile("out", a.out, "the quilt PNG; _qs{C}x{R}a{aspect} is added before the extension")
        .required();
    addLayoutOptions(command, a.layout);
    command.section("display cameras")
        .number("cone", "DEG", a.cone, {1.0, 179.0}, "view cone; sets the views' tan spacing")
        .defaultText("the preset's, else 40")
        .number("baseline", "F", a.baseline, {0.01, 1.0}, "fraction of the grid's width the views span")
        .number("row", "R", a.row, {0.0, 1e6}, "grid row of the views")
        .defaultText("the centre row")
        .choice("fit", a.fit, cli::NameTable<display::TileFit>(kFits),
                "a view of another aspect than the tile: letterboxed or cropped")
        .section("zero-parallax plane")
        .number("focus", "D", a.focus, {-kMaxDisparity, kMaxDisparity},
                "the plane's disparity (px per column step); no autofocus")
        .defaultText("automatic")
        .choiceList("autofocus", a.autofocus, cli::NameTable<display::AutofocusMethod>(kAutofocusMethods),
                    "methods to run: ghost (focus-map ghosting, Eq. 4.14), ghost-centre (weighted to the "
                    "centre), edges (Alg. 10, needs --calibration); the first decides, all are reported")
        .integer("autofocus-hypotheses", "N", a.autofocusHypotheses, {2, 1024}, "planes the autofocus scans")
        .value(
            "autofocus-range", "MIN,MAX", a.autofocusRange,
            [](const std::string& text) {
                const auto range = cli::parseFloatPair("autofocus-range", text);
                if (!(range.first < range.second))
                    throw UsageError("--autofocus-range expects MIN,MAX with MIN < MAX, got '" + text + "'");
                return range;
            },
            "the planes scanned")
        .defaultText("the renderer's focus range")
        .integer("repeats", "N", a.repeats, {1, 100},
                 "runs of each autofocus method; the median time is printed")
        .flag("dof", a.depthOfField,
              "depth of field as a pre-filter: the renderer's (Alg. 5) focused on Alg. 12's focus point")
        .integer("dof-taps", "N", a.depthOfFieldTaps, {0, kMaxDepthOfFieldRadius},
                 "--dof: the blur's taps per side at the largest defocus")
        .section("lenticular panel")
        .text("calibration", "FILE", a.calibration,
              "device calibration JSON (docs/display.md); needed by --autofocus edges and --lenticular")
        .outputFile("lenticular", a.lenticular, "also write the quilt interleaved for --calibration")
        .section("camera path (an MP4 of quilts: --out NAME.mp4)")
        .integer("frames", "N", a.path.frames, {1, display::kMaxPathFrames}, "quilts along the path")
        .value(
            "path-rows", "A,B", a.path.rows,
            [](const std::string& text) { return cli::parseFloatPair("path-rows", text); },
            "the rig moves from grid row A at the first frame to row B at the last")
        .defaultText("stays at --row")
        .value(
            "path-focus", "F0,F1", a.path.focus,
            [](const std::string& text) { return cli::parseFloatPair("path-focus", text); },
            "the zero-parallax plane is pulled from disparity F0 to F1")
        .defaultText("the first frame's plane throughout")
        .integer("fps", "N", a.fps, {1, 240}, "frames per second of the MP4");
    addDatasetOptions(command, a.load);
    addPerPixelFocusOptions(command, a.focusSettings);
    addBackendOptions(command, a.backend);
    command.check([&a] {
        if (a.lenticular && !a.calibration)
            throw UsageError("--lenticular needs --calibration FILE");
        const bool edges = std::find(a.autofocus.begin(), a.autofocus.end(),
                                     display::AutofocusMethod::EdgeEnergy) != a.autofocus.end();
        if (!a.focus && edges && !a.calibration)
            throw UsageError("--autofocus edges measures the interleaved image: it needs --calibration FILE");
        const bool video = isVideo(a.out);
        if (!video && (a.path.frames > 1 || a.path.rows || a.path.focus))
            throw UsageError(
                "a camera path (--frames, --path-rows, --path-focus) writes an MP4: give --out NAME.mp4");
        if (video && a.lenticular)
            throw UsageError("--lenticular writes the panel image of one quilt, not of an MP4's");
        if (a.path.focus && a.focus)
            throw UsageError("--path-focus pulls the zero-parallax plane; it replaces --focus");
        if ((a.path.rows || a.path.focus) && a.path.frames < 2)
            throw UsageError("a path (--path-rows, --path-focus) needs --frames N of at least 2");
    });
    return command;
}

std::string ghostText(const display::GhostStatistics& ghost) {
    char text[160];
    std::snprintf(
        text, sizeof text, "ghost width median %.2f px, p90 %.2f px, max %.2f px, %.1f%% of pixels >= 1 px",
        double(ghost.median), double(ghost.p90), double(ghost.max), 100.0 * double(ghost.visibleFraction));
    return text;
}

// What frame 0 (or the one quilt) chose: the renderer's time, each autofocus method, the plane, the DoF
// point.
void printProduct(const display::QuiltProduct& product, const QuiltArguments& a) {
    std::printf("views rendered in %.1f ms (renderer time; scan range %s..%s px)\n", product.renderMs,
                formatNumber(product.range.min).c_str(), formatNumber(product.range.max).c_str());
    for (const auto& [method, result] : product.autofocus)
        std::printf("autofocus %s: focus %s px, %s, %.1f ms (median of %d)\n",
                    display::autofocusMethodName(method), formatNumber(result.choice.focus).c_str(),
                    ghostText(result.ghost).c_str(), result.milliseconds, a.repeats);
    std::printf("zero-parallax plane: %s px (%s); %s (%.3f px per px of disparity)\n",
                formatNumber(product.zeroParallax).c_str(),
                a.focus        ? "--focus"
                : a.path.focus ? "--path-focus"
                               : display::autofocusMethodName(product.autofocus.front().first),
                ghostText(product.ghost).c_str(), double(product.ghostPixelsPerDisparity));
    if (a.depthOfField)
        std::printf("depth of field focused on %s\n",
                    product.depthOfFieldPoint
                        ? concat("focus-map texel ", product.depthOfFieldPoint->x, ",",
                                 product.depthOfFieldPoint->y, " (disparity ",
                                 formatNumber(product.depthOfFieldPoint->disparity), " px)")
                              .c_str()
                        : "the zero-parallax plane (no texel in focus)");
}

// Frame 0's quilt, then the path's other frames, into an MP4 (odd quilt sides padded at the right and top, as
// the convention pads). Every frame renders its views anew; the plane is frame 0's unless the path pulls it.
void writeVideo(const std::filesystem::path& out, const display::QuiltProduct& first, Renderer& renderer,
                const GridMetadata& grid, const display::QuiltRequest& request, const QuiltArguments& a,
                display::GpuInterleave* interleaver) {
    const ImageRGBA8 even = display::evenSidedQuilt(first.quilt);
    codec::VideoFileWriter writer(out, even.width, even.height, a.fps);
    writer.add(even);
    double renderMs = first.renderMs;
    ProgressBar bar("rendering quilt frames", {.unit = "frames"});
    bar.update(1, a.path.frames);
    for (int frame = 1; frame < a.path.frames; ++frame) {
        const display::QuiltProduct product = display::makeQuilt(
            renderer, grid, display::frameRequest(request, a.path, frame, first.zeroParallax), interleaver);
        writer.add(display::evenSidedQuilt(product.quilt));
        renderMs += product.renderMs;
        bar.update(frame + 1, a.path.frames);
    }
    writer.finish();
    const auto ends = [](const std::optional<std::pair<float, float>>& range, const std::string& fixed) {
        return range ? concat(formatNumber(range->first), " -> ", formatNumber(range->second)) : fixed;
    };
    std::printf("path: %d frames, row %s, zero-parallax plane %s px; views rendered in %.1f ms\n",
                a.path.frames,
                ends(a.path.rows, a.row ? formatNumber(*a.row) : std::string("centre")).c_str(),
                ends(a.path.focus, formatNumber(first.zeroParallax)).c_str(), renderMs);
    std::printf("video: %s (%s, %d x %d px, %d frames, %d fps)\n", out.string().c_str(),
                writer.codecName().c_str(), even.width, even.height, writer.frameCount(), a.fps);
}

int run(const QuiltArguments& a) {
    // The calibration is read first: a bad field fails before any rendering.
    std::optional<display::Calibration> calibration;
    if (a.calibration)
        calibration = display::loadCalibration(*a.calibration);
    const LightField lightField = loadDataset(a.dataset, a.load);
    const GridMetadata& grid = lightField.grid;
    const LayoutChoice layout = chooseLayout(a.layout, grid.width, grid.height);
    const std::filesystem::path out = quiltOutputPath(a.out, layout.layout);

    display::QuiltRequest request;
    request.layout = layout.layout;
    request.cameras.viewConeDegrees = a.cone.value_or(layout.viewConeDegrees);
    request.cameras.baseline = a.baseline;
    request.cameras.row = a.row;
    request.fit = a.fit;
    request.rendering = a.focusSettings;
    request.zeroParallax = a.focus;
    request.autofocus = a.autofocus;
    request.autofocusHypotheses = a.autofocusHypotheses;
    request.autofocusRepeats = a.repeats;
    if (a.autofocusRange)
        request.autofocusRange = FocusRange{a.autofocusRange->first, a.autofocusRange->second};
    request.calibration = calibration;
    request.interleaveResult = a.lenticular.has_value();
    request.depthOfField = a.depthOfField;
    request.depthOfFieldTaps = a.depthOfFieldTaps;

    RendererBackend backend(a.backend.backend, a.backend.device);
    const std::unique_ptr<Renderer> renderer = backend.create(lightField);
    std::unique_ptr<Interleaver> interleaver;
    if (calibration)
        interleaver = std::make_unique<Interleaver>(a.backend.backend == Backend::Cpu, a.backend.device);
    std::printf("backend %s: %s\n", backendName(backend.backend()), backend.deviceName().c_str());
    std::printf("quilt %s: %d x %d views (%d), tiles %d x %d px, aspect %s, cone %s deg\n",
                layout.preset.empty() ? "custom" : layout.preset.c_str(), request.layout.columns,
                request.layout.rows, request.layout.viewCount(), request.layout.tileWidth(),
                request.layout.tileHeight(), formatNumber(request.layout.aspect).c_str(),
                formatNumber(request.cameras.viewConeDegrees).c_str());

    const bool video = isVideo(a.out);
    display::validate(a.path, grid);
    const display::QuiltProduct product = [&] {
        ProgressBar bar(video ? "rendering the first frame's views" : "rendering views");
        return display::makeQuilt(*renderer, grid, display::frameRequest(request, a.path, 0, std::nullopt),
                                  interleaver ? interleaver->gpu() : nullptr, bar.callback());
    }();
    printProduct(product, a);
    if (video) {
        writeVideo(out, product, *renderer, grid, request, a, interleaver ? interleaver->gpu() : nullptr);
        return 0;
    }
    writePng(out, product.quilt);
    std::printf("quilt: %s (%d x %d px)\n", out.string().c_str(), product.quilt.width, product.quilt.height);
    if (product.panel) {
        writePng(*a.lenticular, *product.panel);
        std::printf("lenticular: %s (%d x %d px, %s, interleave %.2f ms)\n", a.lenticular->c_str(),
                    product.panel->width, product.panel->height, interleaver->description().c_str(),
                    product.interleaveMs);
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> quiltCommand() {
    return std::make_unique<cli::DeclaredCommand<QuiltArguments>>(declare, run);
}

} // namespace lf::tools
