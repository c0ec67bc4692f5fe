#include "Tools/DisplayOptions.hpp"

#include "CommandLine/ValueParsing.hpp"
#include "Core/Error.hpp"
#include "Display/Interleave.hpp"

#include <chrono>
#include <vector>

namespace lf::tools {

using cli::UsageError;

namespace {

// The presets' --preset spellings as a name table (each name's index into displayPresets()).
cli::NameTable<int> presetTable() {
    static const std::vector<std::pair<int, std::string_view>> table = [] {
        std::vector<std::pair<int, std::string_view>> names;
        for (const display::DisplayPreset& preset : display::displayPresets())
            names.emplace_back(int(names.size()), preset.name);
        return names;
    }();
    return table;
}

std::pair<int, int> parseLayout(const std::string& text) {
    return cli::parseSize("layout", text, 1, display::kMaxQuiltViews);
}

} // namespace

void addQuiltFileLayoutOptions(cli::Command& command, LayoutOptions& options) {
    command.value("layout", "CxR", options.layout, parseLayout, "columns x rows of the quilt")
        .defaultText("from the file name's _qs suffix")
        .number("aspect", "A", options.aspect, {0.01, 100.0},
                "a view's width / height as the display shows it")
        .defaultText("from the file name, else the tile's");
}

void addLayoutOptions(cli::Command& command, LayoutOptions& options) {
    command.section("quilt layout (DESIGN §7)")
        .value(
            "preset", "NAME", options.preset,
            [](const std::string& text) {
                return std::string(
                    presetTable()[std::size_t(cli::parseName("preset", text, presetTable()))].second);
            },
            "a device's quilt: " + display::presetNames())
        .value("layout", "CxR", options.layout, parseLayout,
               "a custom quilt of C columns x R rows (no --preset)")
        .size("tile", "WxH", options.tileWidth, options.tileHeight, {1, 16384}, "--layout: tile size")
        .defaultText("the views' size")
        .number("aspect", "A", options.aspect, {0.01, 100.0},
                "--layout: a view's width / height on the display")
        .defaultText("the tile's");
}

LayoutChoice chooseLayout(const LayoutOptions& options, int tileWidth, int tileHeight) {
    LayoutChoice choice;
    const bool custom = options.layout || options.tileWidth > 0 || options.aspect;
    if (options.preset && custom)
        throw UsageError("--preset sets the whole quilt; --layout, --tile and --aspect are for a custom one");
    if (options.preset) {
        const display::DisplayPreset& found = display::findPreset(*options.preset);
        choice.layout = found.layout;
        choice.viewConeDegrees = found.viewConeDegrees;
        choice.preset = std::string(found.name);
        return choice;
    }
    if (!options.layout)
        throw UsageError(
            concat("choose a display with --preset (", display::presetNames(), ") or --layout CxR"));
    if (options.layout->first * options.layout->second > display::kMaxQuiltViews)
        throw UsageError(concat("--layout ", options.layout->first, "x", options.layout->second, " has ",
                                options.layout->first * options.layout->second, " views; at most ",
                                display::kMaxQuiltViews));
    if (options.tileWidth > 0) {
        tileWidth = options.tileWidth;
        tileHeight = options.tileHeight;
    }
    choice.layout =
        display::layoutForTiles(options.layout->first, options.layout->second, tileWidth, tileHeight);
    if (options.aspect)
        choice.layout.aspect = *options.aspect;
    display::validate(choice.layout);
    return choice;
}

std::filesystem::path quiltOutputPath(const std::filesystem::path& out, const display::QuiltLayout& layout) {
    const std::string extension = out.has_extension() ? out.extension().string() : ".png";
    const std::string suffix = display::quiltSuffix(layout);
    const std::string stem = out.stem().string();
    if (stem.size() >= suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
        return out;
    if (display::parseQuiltFileName(out.filename().string()))
        throw UsageError(concat("--out ", out.string(), " names another quilt than ", suffix.substr(1)));
    return out.parent_path() / (out.stem().string() + suffix + extension);
}

display::QuiltLayout quiltLayoutOf(const std::filesystem::path& file, int width, int height,
                                   const LayoutOptions& options) {
    display::QuiltLayout result;
    result.width = width;
    result.height = height;
    const auto named = display::parseQuiltFileName(file.filename().string());
    if (options.layout)
        std::tie(result.columns, result.rows) = *options.layout;
    else if (named)
        std::tie(result.columns, result.rows) = std::pair(named->columns, named->rows);
    else
        throw UsageError(concat(file.string(), " does not end in _qs{C}x{R}a{aspect}; give --layout CxR"));
    // The name's aspect has 6 significant digits: when it is the tile's own at that precision, the tile's
    // exact aspect is meant (a custom quilt's), so the panel is the one `lightfield quilt` made.
    const double tileAspect = double(result.tileWidth()) / double(std::max(1, result.tileHeight()));
    result.aspect = tileAspect;
    if (options.aspect)
        result.aspect = *options.aspect;
    else if (named && !options.layout)
        result.aspect = named->aspect;
    display::QuiltLayout tileShaped = result;
    tileShaped.aspect = tileAspect;
    if (display::quiltSuffix(tileShaped) == display::quiltSuffix(result))
        result.aspect = tileAspect;
    display::validate(result);
    return result;
}

Interleaver::Interleaver(bool reference, DeviceChoice device) {
    if (reference)
        return;
    gpu::ContextOptions options;
    options.device = device;
    context_ = std::make_unique<gpu::Context>(options);
    pass_ = std::make_unique<display::GpuInterleave>(*context_);
}

Interleaver::~Interleaver() = default;

ImageRGBA8 Interleaver::interleave(const ImageRGBA8& quilt, const display::QuiltLayout& layout,
                                   const display::Calibration& calibration, double& milliseconds) {
    if (pass_) {
        pass_->setQuilt(quilt, layout);
        ImageRGBA8 panel = pass_->interleave(calibration);
        milliseconds = pass_->lastPassMs();
        return panel;
    }
    const auto start = std::chrono::steady_clock::now();
    ImageRGBA8 panel = display::interleave(quilt, layout, calibration);
    milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return panel;
}

std::string Interleaver::description() const {
    return context_ ? context_->deviceName() : std::string("CPU reference");
}

} // namespace lf::tools
