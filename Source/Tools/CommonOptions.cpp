#include "Tools/CommonOptions.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/ProgressBar.hpp"
#include "Render/FocusOptionNames.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>

namespace lf::tools {

using namespace std::string_view_literals;

namespace {

constexpr std::array kMapScales{std::pair{1, "1"sv}, std::pair{2, "1/2"sv}, std::pair{4, "1/4"sv},
                                std::pair{8, "1/8"sv}};
constexpr std::array kDispersionViewCounts{std::pair{4, "4"sv}, std::pair{16, "16"sv}};
constexpr std::array kOnOff{std::pair{false, "off"sv}, std::pair{true, "on"sv}};

// Outer bounds of the disparities typed on the command line (px per column step): far beyond any real
// light field, they only keep typos finite.
constexpr double kMaxDisparity = 1000.0;

FocusRange parseRange(const std::string& text) {
    const auto [min, max] = cli::parseFloatPair("range", text);
    if (!(min < max)) {
        throw UsageError("--range expects MIN,MAX with MIN < MAX, got '" + text + "'");
    }
    return {min, max};
}

// "median,kuwahara" or "median+kuwahara" (the '+' spelling fits inside a benchmark configuration), or none.
std::vector<MapFilter> parseFilters(const std::string& text) {
    std::vector<MapFilter> filters;
    if (text == "none") {
        return filters;
    }
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find_first_of(",+", start), text.size());
        const std::string name = text.substr(start, end - start);
        filters.push_back(cli::parseName("filters", name, OptionNameTable<MapFilter>(names<MapFilter>())));
        start = end + 1;
    }
    if (filters.size() > kMaxMapFilters) {
        throw UsageError(concat("--filters: at most ", kMaxMapFilters, " filters, got ", filters.size()));
    }
    return filters;
}

std::string filterList(const std::vector<MapFilter>& filters) {
    const std::string list = cli::joinList(filters, ",", [](MapFilter filter) { return optionName(filter); });
    return list.empty() ? "none" : list;
}

DepthOfField parseDepthOfField(const std::string& text) {
    const std::vector<std::string> parts = cli::detail::splitList(text);
    if (parts.size() < 2 || parts.size() > 3 ||
        std::count(text.begin(), text.end(), ',') + 1 != long(parts.size())) {
        throw UsageError("--dof expects FOCUS,RANGE[,TAPS], got '" + text + "'");
    }
    DepthOfField dof;
    dof.enabled = true;
    dof.focusDisparity = cli::parseNumber("dof", parts[0], -float(kMaxDisparity), float(kMaxDisparity));
    dof.range = cli::parseNumber("dof", parts[1], 0.0f, float(kMaxDisparity));
    if (parts.size() == 3) {
        dof.maxKernelRadius = int(cli::parseInteger("dof", parts[2], 0, kMaxDepthOfFieldRadius));
    }
    return dof;
}

NovelView parseView(const std::string& text) {
    const auto [column, row] = cli::parseFloatPair("view", text);
    return {column, row};
}

// --method and --focus depend on each other (--focus implies blend and contradicts another method), so
// they are read here and resolved after parsing.
struct MethodChoice {
    std::optional<FocusMethod> method;
    std::optional<float> blendFocus;
};

void addScanOptions(Command& command, FocusSettings& settings) {
    command.section("focus scan")
        .choice("scan", settings.scan, names<ScanMethod>(), "how the hypotheses are visited")
        .choice("dispersion", settings.dispersion, names<DispersionMetric>(), "dispersion metric")
        .choice("colour", settings.colourDistance, names<ColourDistance>(), "colour distance")
        .choice("edges", settings.edges, names<EdgeSampling>(), "out-of-image sampling")
        .choice("resampling", settings.resampling, names<Resampling>(),
                "how synthesis reads the views: the linear filter, or Catmull-Rom cubic (sharper)")
        .number("luma-weight", "W", settings.lumaWeight, {0.0, kMaxLumaWeight},
                "weight of |dY| in --colour wyuv")
        .integer("early-steps", "N", settings.earlyTerminationSteps, {1, kMaxHypotheses},
                 "visits without a new best that end the early, variable-early and random scans")
        .integer("starts", "N", settings.gradientStarts, {1, kMaxHypotheses}, "starts of --scan gradient")
        .integer("refine", "N", settings.pyramidRefineSteps, {0, kMaxHypotheses},
                 "--scan pyramid: +-N full-resolution hypotheses around the coarse optimum")
        .choice(
            "sub-step", settings.subStep, cli::NameTable<bool>(kOnOff),
            "sub-step refinement: the vertex of the parabola through the best hypothesis and its neighbours")
        .choice("occlusion", settings.occlusionDispersion, cli::NameTable<bool>(kOnOff),
                "occlusion-aware dispersion: also cost the views without each quadrant (for 4 views, each "
                "triple), keep the cheapest")
        .number("occlusion-penalty", "P", settings.occlusionPenalty, {1.0, kMaxOcclusionPenalty},
                "--occlusion: how much less a subset must disperse than all the views to win")
        .number("tap-sigma", "S", settings.tapSigma, {0.0, kMaxSigma},
                "edge-aware aggregation: block tap weight exp(-d/S), d its colour distance from the centre "
                "tap; 0 = off")
        .number("guide-sigma", "S", settings.guideSigma, {kMinGuideSigma, kMaxSigma},
                "--filters wmedian: neighbour weight exp(-d/S), d the distance of the guide colours")
        .number("blend-sigma", "S", settings.blendSigma, {0.0, kMaxSigma},
                "occlusion-aware blending: view weight exp(-(d/S)^2), d its distance from the consensus "
                "colour; 0 = off");
}

} // namespace

cli::NameTable<int> mapScaleNames() {
    return kMapScales;
}

void addDatasetArgument(Command& command, std::string& dataset) {
    command.argument("DATASET", dataset, "light field folder (docs/datasets.md) or .lfa asset");
}

void addDatasetOptions(Command& command, LoadOptions& load) {
    command.section("dataset")
        .flag("flip-columns", load.flipColumns,
              "the folder stores columns right to left (overrides its metadata)")
        .flag("flip-rows", load.flipRows, "the folder stores rows bottom to top (overrides its metadata)")
        .value("range", "MIN,MAX", load.focusRange, parseRange,
               "focus range, disparity in px per column step of the dataset grid (MIN < MAX)");
}

namespace {

// The per-pixel scan's options, with the renderer's depth of field (--dof) when `depthOfField`.
void addScanFocusOptions(Command& command, FocusSettings& settings, bool depthOfField) {
    command
        .flag("auto-range", settings.autoRange,
              "estimate the focus range (Alg. 4) even when the dataset has one")
        .integer("hypotheses", "N", settings.hypotheses, {kMinHypotheses, kMaxHypotheses},
                 "focus hypotheses scanned")
        .choice("views", settings.dispersionViews, cli::NameTable<int>(kDispersionViewCounts),
                "views measured for dispersion")
        .choice("block", settings.block, names<BlockPattern>(), "block sampling pattern")
        .number("radius", "PX", settings.blockRadius, {0.0, kMaxBlockRadius},
                "pinwheel radius in px; 0 = automatic")
        .flagWithNumber("saddle", "SENS", settings.saddleDetection, settings.saddleSensitivity,
                        {0.0, kMaxDisparity}, "saddle detection (Alg. 2) with sensitivity SENS")
        .flag("border", settings.borderDetection, "border detection (Alg. 3)")
        .number("border-threshold", "T", settings.borderThreshold, {0.0, 1.0},
                "--border: the end wins at most T x the curve's contrast above the minimum")
        .number("border-tolerance", "T", settings.borderTolerance, {0.0, 1.0},
                "--border: ... and on a tail whose steps are at most T x the contrast")
        .value("filters", "LIST", settings.filters, parseFilters,
               "focus-map filters in order, from median|kuwahara|snn|wmedian joined by ',' or '+', or none")
        .defaultText(filterList(settings.filters));
    if (depthOfField)
        command
            .value("dof", "FOCUS,RANGE[,TAPS]", settings.depthOfField, parseDepthOfField,
                   concat("depth of field (Alg. 5): disparity FOCUS and RANGE around it stay sharp, the blur "
                          "reaches TAPS taps per side (0..",
                          kMaxDepthOfFieldRadius, ", default ", DepthOfField{}.maxKernelRadius,
                          ") at the largest defocus"))
            .defaultText("off");
    command.choice("map-scale", settings.mapDivisor, mapScaleNames(),
                   "focus map resolution relative to the output");
    addScanOptions(command, settings);
}

} // namespace

void addFocusOptions(Command& command, FocusSettings& settings) {
    const auto choice = std::make_shared<MethodChoice>(); // owned by the check below, so by the command
    command.section("focus")
        .choice("method", choice->method, names<FocusMethod>(),
                "perpixel: per-pixel focus scan, blend: one fixed focus, global: the best single focus")
        .defaultText(std::string(optionName(settings.method)))
        .number("focus", "D", choice->blendFocus, {-kMaxDisparity, kMaxDisparity},
                "the disparity of --method blend, which it implies")
        .defaultText(cli::formatNumber(settings.fixedFocus));
    addScanFocusOptions(command, settings, true);
    command.check([choice, &settings] {
        if (choice->blendFocus) {
            if (choice->method && *choice->method != FocusMethod::Blend) {
                throw UsageError("--focus sets the disparity of --method blend, but --method is '" +
                                 std::string(optionName(*choice->method)) + "'");
            }
            settings.method = FocusMethod::Blend;
            settings.fixedFocus = *choice->blendFocus;
        } else if (choice->method) {
            settings.method = *choice->method;
        }
        validate(settings);
    });
}

void addPerPixelFocusOptions(Command& command, FocusSettings& settings) {
    command.section("focus (of every view, per pixel)");
    addScanFocusOptions(command, settings, false);
    command.check([&settings] { validate(settings); });
}

void addDeviceOption(Command& command, DeviceChoice& device) {
    command.choice("device", device, deviceChoiceNames(), "Vulkan device (LF_DEVICE overrides)");
}

void addBackendOptions(Command& command, BackendChoice& choice) {
    command.section("backend").choice("backend", choice.backend, backendNames(),
                                      "the Vulkan renderer or the CPU reference");
    command.choice("device", choice.device, deviceChoiceNames(),
                   "Vulkan device for --backend gpu (LF_DEVICE overrides)");
}

void addViewOption(Command& command, std::vector<NovelView>& views, const std::string& help) {
    command.values("view", "C,R", views, parseView, help);
}

void requireInsideGrid(const NovelView& view, const GridMetadata& grid) {
    if (view.column < 0.0f || view.row < 0.0f || view.column > float(grid.columns - 1) ||
        view.row > float(grid.rows - 1)) {
        fail(Errc::InvalidArgument, "view ", cli::formatNumber(view.column), ",", cli::formatNumber(view.row),
             " is outside the ", grid.columns, " x ", grid.rows, " grid (columns 0..", grid.columns - 1,
             ", rows 0..", grid.rows - 1, ")");
    }
}

bool isAssetFile(const std::string& path) {
    std::error_code error;
    return lfa::looksLikeLfa(path) || (std::filesystem::is_regular_file(path, error) &&
                                       std::filesystem::path(path).extension() == ".lfa");
}

LightField loadDataset(const std::string& folder, LoadOptions options) {
    ProgressBar bar("loading " + folder);
    if (!isAssetFile(folder)) {
        options.progress = bar.callback();
        return loadLightField(folder, options);
    }
    // A cooked asset: every view decoded through the codec's ViewDecoder, then used like a folder.
    if (options.flipColumns || options.flipRows) {
        throw UsageError(
            "--flip-columns and --flip-rows apply to folders; an .lfa stores its views in order");
    }
    if (options.spacingX || options.spacingY || options.fovX || options.d0) {
        throw UsageError("camera overrides apply to folders; an .lfa carries its own camera metadata");
    }
    LightField lightField = cook::decodeLightField(lfa::Reader::open(folder), bar.callback());
    if (options.focusRange) {
        lightField.grid.focusRange = options.focusRange;
    }
    return lightField;
}

} // namespace lf::tools
