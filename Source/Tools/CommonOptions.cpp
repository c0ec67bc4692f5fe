#include "Tools/CommonOptions.hpp"

#include "Core/ImageIO.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <algorithm>
#include <filesystem>

namespace lf::tools {

void addDatasetOptions(ArgumentParser& parser) {
    parser.section("dataset")
        .flag("flip-columns", "the folder stores columns right to left (overrides its metadata)")
        .flag("flip-rows", "the folder stores rows bottom to top (overrides its metadata)")
        .option("range", "MIN,MAX", "focus range, disparity in px per column step of the dataset grid");
}

namespace {

// The scan's variant options (DESIGN §2, docs/method.md): spelled by Render/FocusOptionNames.
void addScanOptions(ArgumentParser& parser) {
    const FocusSettings defaults;
    parser.section("focus scan")
        .option("scan", "S",
                concat("how the hypotheses are visited: ", optionChoices<ScanMethod>(), " (default ",
                       optionName(defaults.scan), ")"))
        .option("dispersion", "D",
                concat("dispersion metric: ", optionChoices<DispersionMetric>(), " (default ",
                       optionName(defaults.dispersion), ")"))
        .option("colour", "C",
                concat("colour distance: ", optionChoices<ColourDistance>(), " (default ",
                       optionName(defaults.colourDistance), ")"))
        .option("edges", "E",
                concat("out-of-image sampling: ", optionChoices<EdgeSampling>(), " (default ",
                       optionName(defaults.edges), ")"))
        .option("luma-weight", "W",
                concat("weight of |dY| in --colour wyuv, 0..16 (default ", defaults.lumaWeight, ")"))
        .option(
            "early-steps", "N",
            concat("visits without a new best that end the early, variable-early and random scans (default ",
                   defaults.earlyTerminationSteps, ")"))
        .option("starts", "N", concat("starts of --scan gradient (default ", defaults.gradientStarts, ")"))
        .option("refine", "N",
                concat("--scan pyramid: +-N full-resolution hypotheses around the coarse optimum (default ",
                       defaults.pyramidRefineSteps, ")"))
        .option("sub-step", "on|off",
                concat("sub-step refinement: the parabola through the best hypothesis and its neighbours (default ",
                       defaults.subStep ? "on" : "off", ")"))
        .option("occlusion", "on|off",
                concat("occlusion-aware dispersion: also cost each half-set of the views, keep the best (default ",
                       defaults.occlusionDispersion ? "on" : "off", ")"))
        .option("occlusion-penalty", "P",
                concat("how much better a half-set must agree than all views, 1..16 (default ",
                       defaults.occlusionPenalty, ")"))
        .option("tap-sigma", "S",
                concat("edge-aware aggregation: tap weight exp(-d/S) by colour distance from the centre tap, "
                       "0 = off, 0..16 (default ",
                       defaults.tapSigma, ")"))
        .option("guide-sigma", "S",
                concat("--filters wmedian: neighbour weight exp(-d/S) by guide colour distance, (0, 16] (default ",
                       defaults.guideSigma, ")"))
        .option("blend-sigma", "S",
                concat("occlusion-aware blending: view weight exp(-(d/S)^2) by distance from the consensus colour, "
                       "0 = off, 0..16 (default ",
                       defaults.blendSigma, ")"));
}

bool parseOnOff(const char* option, const std::string& text) {
    return parseChoice(option, text, "on|off") == 0;
}

// A bad name is a usage error like every other bad option value.
template <class E>
E parseScanOption(const char* option, const std::string& text) {
    try {
        return parseOption<E>(option, text);
    } catch (const Error& error) {
        throw UsageError(error.what());
    }
}

void readScanOptions(const ParsedArguments& arguments, FocusSettings& settings) {
    if (const auto text = arguments.value("scan")) {
        settings.scan = parseScanOption<ScanMethod>("--scan", *text);
    }
    if (const auto text = arguments.value("dispersion")) {
        settings.dispersion = parseScanOption<DispersionMetric>("--dispersion", *text);
    }
    if (const auto text = arguments.value("colour")) {
        settings.colourDistance = parseScanOption<ColourDistance>("--colour", *text);
    }
    if (const auto text = arguments.value("edges")) {
        settings.edges = parseScanOption<EdgeSampling>("--edges", *text);
    }
    if (const auto text = arguments.value("luma-weight")) {
        settings.lumaWeight = parseFloat("luma-weight", *text, 0.0f, 16.0f);
    }
    if (const auto text = arguments.value("early-steps")) {
        settings.earlyTerminationSteps = parseInt("early-steps", *text, 1, 256);
    }
    if (const auto text = arguments.value("starts")) {
        settings.gradientStarts = parseInt("starts", *text, 1, 256);
    }
    if (const auto text = arguments.value("refine")) {
        settings.pyramidRefineSteps = parseInt("refine", *text, 0, 256);
    }
    if (const auto text = arguments.value("sub-step")) {
        settings.subStep = parseOnOff("sub-step", *text);
    }
    if (const auto text = arguments.value("occlusion")) {
        settings.occlusionDispersion = parseOnOff("occlusion", *text);
    }
    if (const auto text = arguments.value("occlusion-penalty")) {
        settings.occlusionPenalty = parseFloat("occlusion-penalty", *text, 1.0f, 16.0f);
    }
    if (const auto text = arguments.value("tap-sigma")) {
        settings.tapSigma = parseFloat("tap-sigma", *text, 0.0f, 16.0f);
    }
    if (const auto text = arguments.value("guide-sigma")) {
        settings.guideSigma = parseFloat("guide-sigma", *text, 1e-6f, 16.0f);
    }
    if (const auto text = arguments.value("blend-sigma")) {
        settings.blendSigma = parseFloat("blend-sigma", *text, 0.0f, 16.0f);
    }
}

} // namespace

void addFocusOptions(ArgumentParser& parser) {
    parser.section("focus")
        .option("method", "M",
                "perpixel (per-pixel focus scan, default), blend (one fixed focus), global "
                "(best single focus)")
        .option("focus", "D", "disparity for --method blend (default 0); implies blend")
        .flag("auto-range", "estimate the focus range (Alg. 4) even when the dataset has one")
        .option("hypotheses", "N", "focus hypotheses scanned, 2..256 (default 32)")
        .option("views", "4|16", "views measured for dispersion (default 4)")
        .option("block", "single|pinwheel", "block sampling pattern (default pinwheel)")
        .option("radius", "PX", "pinwheel radius in px; 0 = automatic (default)")
        .optionalValue("saddle", "SENS", "saddle detection (Alg. 2), sensitivity SENS (default 1)")
        .flag("border", "border detection (Alg. 3)")
        .option("filters", "LIST",
                "focus-map filters in order, from median|kuwahara|snn|wmedian separated by ',' or '+', or none "
                "(default median)")
        .option("dof", "FOCUS,RANGE[,TAPS]",
                "depth of field (Alg. 5): disparity FOCUS and RANGE around it stay sharp, blur reaches TAPS "
                "taps per side at the largest defocus (default 8)")
        .option("map-scale", "S", "focus map resolution: 1, 1/2, 1/4 or 1/8 of the output (default 1)");
    addScanOptions(parser);
}

std::vector<MapFilter> parseMapFilters(const std::string& option, const std::string& text) {
    std::vector<MapFilter> filters;
    const std::string what = "--" + option + " filter";
    if (text == "none") {
        return filters;
    }
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find_first_of(",+", start), text.size());
        const std::string name = text.substr(start, end - start);
        try {
            filters.push_back(parseOption<MapFilter>(what, name));
        } catch (const Error& error) {
            throw UsageError(std::string(error.what()) + " (or 'none')");
        }
        start = end + 1;
    }
    if (filters.size() > kMaxMapFilters) {
        throw UsageError(concat(what, "s: at most ", kMaxMapFilters, ", got ", filters.size()));
    }
    return filters;
}

namespace {

DepthOfField parseDepthOfField(const std::string& text) {
    const std::size_t first = text.find(',');
    if (first == std::string::npos) {
        throw UsageError("--dof expects FOCUS,RANGE[,TAPS], got '" + text + "'");
    }
    const std::size_t second = text.find(',', first + 1);
    DepthOfField dof;
    dof.enabled = true;
    dof.focusDisparity = parseFloat("dof", text.substr(0, first), -1000.0f, 1000.0f);
    dof.range = parseFloat("dof", text.substr(first + 1, second - first - 1), 0.0f, 1000.0f);
    if (second != std::string::npos) {
        dof.maxKernelRadius = parseInt("dof", text.substr(second + 1), 0, kMaxDepthOfFieldRadius);
    }
    return dof;
}

} // namespace

void readFilterAndEffectOptions(const ParsedArguments& arguments, FocusSettings& settings) {
    if (const auto text = arguments.value("filters")) {
        settings.filters = parseMapFilters("filters", *text);
    }
    if (const auto text = arguments.value("dof")) {
        settings.depthOfField = parseDepthOfField(*text);
    }
}

void addBackendOptions(ArgumentParser& parser) {
    parser.section("backend")
        .option("backend", "gpu|cpu", "Vulkan renderer (default) or the CPU reference")
        .option("device", "auto|gpu|cpu",
                "Vulkan device for --backend gpu (default auto; LF_DEVICE overrides)");
}

LoadOptions readLoadOptions(const ParsedArguments& arguments) {
    LoadOptions options;
    if (arguments.has("flip-columns")) {
        options.flipColumns = true;
    }
    if (arguments.has("flip-rows")) {
        options.flipRows = true;
    }
    if (const auto text = arguments.value("range")) {
        const auto [min, max] = parseFloatPair("range", *text);
        if (!(min < max)) {
            throw UsageError("--range expects MIN,MAX with MIN < MAX, got '" + *text + "'");
        }
        options.focusRange = FocusRange{min, max};
    }
    return options;
}

FocusSettings readFocusSettings(const ParsedArguments& arguments, const FocusSettings& base) {
    FocusSettings settings = base;
    if (const auto text = arguments.value("method")) {
        settings.method = FocusMethod(parseChoice("method", *text, "perpixel|blend|global"));
    }
    if (const auto text = arguments.value("focus")) {
        if (arguments.has("method") && settings.method != FocusMethod::Blend) {
            throw UsageError("--focus sets the disparity of --method blend, but --method is '" +
                             *arguments.value("method") + "'");
        }
        settings.method = FocusMethod::Blend;
        settings.fixedFocus = parseFloat("focus", *text, -1000.0f, 1000.0f);
    }
    settings.autoRange = arguments.has("auto-range");
    if (const auto text = arguments.value("hypotheses")) {
        settings.hypotheses = parseInt("hypotheses", *text, 2, 256);
    }
    if (const auto text = arguments.value("views")) {
        settings.dispersionViews = parseChoice("views", *text, "4|16") == 0 ? 4 : 16;
    }
    if (const auto text = arguments.value("block")) {
        settings.block = parseChoice("block", *text, "single|pinwheel") == 0 ? BlockPattern::Single
                                                                             : BlockPattern::Pinwheel5;
    }
    if (const auto text = arguments.value("radius")) {
        settings.blockRadius = parseFloat("radius", *text, 0.0f, 64.0f);
    }
    if (arguments.has("saddle")) {
        settings.saddleDetection = true;
        if (const auto text = arguments.value("saddle"); text && !text->empty()) {
            settings.saddleSensitivity = parseFloat("saddle", *text, 0.0f, 1000.0f);
        }
    }
    settings.borderDetection = arguments.has("border");
    readFilterAndEffectOptions(arguments, settings);
    if (const auto text = arguments.value("map-scale")) {
        settings.mapDivisor = parseMapScale("map-scale", *text);
    }
    readScanOptions(arguments, settings);
    validate(settings);
    return settings;
}

BackendChoice readBackendChoice(const ParsedArguments& arguments) {
    BackendChoice choice;
    if (const auto text = arguments.value("backend")) {
        choice.backend = parseChoice("backend", *text, "gpu|cpu") == 0 ? Backend::Gpu : Backend::Cpu;
    }
    if (const auto text = arguments.value("device")) {
        choice.device = DeviceChoice(parseChoice("device", *text, "auto|gpu|cpu"));
    }
    return choice;
}

std::optional<std::string> readJsonPath(const ParsedArguments& arguments) {
    return readOutputPath(arguments, "json");
}

std::optional<std::string> readOutputPath(const ParsedArguments& arguments, const std::string& option) {
    const auto path = arguments.value(option);
    if (!path) {
        return std::nullopt;
    }
    if (path->empty()) {
        throw UsageError("--" + option + " expects a file name");
    }
    const std::filesystem::path parent = std::filesystem::absolute(*path).parent_path();
    std::error_code error;
    if (!std::filesystem::is_directory(parent, error)) {
        fail("cannot write --", option, " ", *path, ": folder ", parent.string(), " does not exist");
    }
    return path;
}

void requireInsideGrid(const NovelView& view, const GridMetadata& grid) {
    if (view.column < 0.0f || view.row < 0.0f || view.column > float(grid.columns - 1) ||
        view.row > float(grid.rows - 1)) {
        fail("view ", formatNumber(view.column), ",", formatNumber(view.row), " is outside the ",
             grid.columns, " x ", grid.rows, " grid (columns 0..", grid.columns - 1, ", rows 0..",
             grid.rows - 1, ")");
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

const char* methodName(FocusMethod method) {
    switch (method) {
    case FocusMethod::PerPixel:
        return "perpixel";
    case FocusMethod::Blend:
        return "blend";
    case FocusMethod::Global:
        return "global";
    }
    return "perpixel";
}

const char* blockName(BlockPattern block) {
    return block == BlockPattern::Single ? "single" : "pinwheel";
}

std::vector<NovelView> readViews(const ParsedArguments& arguments) {
    std::vector<NovelView> views;
    for (const std::string& text : arguments.values("view")) {
        const auto [column, row] = parseFloatPair("view", text);
        views.push_back({column, row});
    }
    return views;
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeFileAtomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

} // namespace lf::tools
