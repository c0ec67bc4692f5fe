// lightfield render: novel views at continuous positions of the dataset grid, with their focus maps.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

namespace lf::tools {

namespace fs = std::filesystem;

namespace {

ArgumentParser renderParser() {
    ArgumentParser parser(
        "lightfield render", "DATASET --view C,R [--view C,R ...] --out DIR [options]",
        "Renders novel views of a light field folder at continuous grid positions and writes,\n"
        "per view, view_C_R.png (the view), focus_C_R.pfm (the focus map, disparity in px)\n"
        "and focus_C_R.png (the map in false colour over the scan range).");
    parser.positional("DATASET", "light field folder (see docs/datasets.md)")
        .option("view", "C,R", "grid position, column then row, e.g. 3.5,2 (0,0 is the top-left view)", true)
        .option("out", "DIR", "output folder, created when missing");
    addDatasetOptions(parser);
    addFocusOptions(parser);
    addBackendOptions(parser);
    return parser;
}

// Blend and global focus give a 1 x 1 map; the written map has the scan's map resolution either way,
// so every method's focus_C_R.pfm can be compared pixel by pixel.
ImageF expandedMap(const ImageF& map, const GridMetadata& grid, int divisor) {
    if (map.width != 1 || map.height != 1) {
        return map;
    }
    return ImageF((grid.width + divisor - 1) / divisor, (grid.height + divisor - 1) / divisor, 1,
                  map.data[0]);
}

void prepareOutputFolder(const fs::path& folder) {
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error)) {
        fail(Errc::InvalidArgument, "output path ", folder.string(), " exists and is not a folder");
    }
    fs::create_directories(folder, error);
    if (error) {
        fail(Errc::BadAsset, "cannot create output folder ", folder.string(), ": ", error.message());
    }
}

} // namespace

int runRender(std::span<const std::string> arguments) {
    const ArgumentParser parser = renderParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    std::vector<NovelView> views = readViews(parsed);
    if (views.empty()) {
        throw UsageError("'lightfield render' needs at least one --view C,R");
    }
    const auto out = parsed.value("out");
    if (!out || out->empty()) {
        throw UsageError("'lightfield render' needs --out DIR");
    }
    const FocusSettings settings = readFocusSettings(parsed);
    const BackendChoice choice = readBackendChoice(parsed);

    const LightField lightField = loadDataset(parsed.positionals[0], readLoadOptions(parsed));
    for (const NovelView& view : views) {
        requireInsideGrid(view, lightField.grid);
    }
    const fs::path folder(*out);
    prepareOutputFolder(folder);

    RendererBackend backend(choice.backend, choice.device);
    const std::unique_ptr<Renderer> renderer = backend.create(lightField);
    std::printf("backend %s: %s\n", backendName(backend.backend()), backend.deviceName().c_str());
    for (const NovelView& view : views) {
        const RenderResult result = renderer->render(view, settings);
        const std::string suffix = formatNumber(view.column) + "_" + formatNumber(view.row);
        const ImageF map = expandedMap(result.focusMap, lightField.grid, settings.mapDivisor);
        writePng(folder / ("view_" + suffix + ".png"), result.colour);
        writePfm(folder / ("focus_" + suffix + ".pfm"), map);
        writePng(folder / ("focus_" + suffix + ".png"), falseColour(map, result.range.min, result.range.max));
        const Timings& t = result.timings;
        std::printf("view %s,%s: range %.3f ms, focus %.3f ms, filter %.3f ms, synthesis %.3f ms, depth of "
                    "field %.3f ms, "
                    "total %.3f ms (scan range %s..%s px)\n",
                    formatNumber(view.column).c_str(), formatNumber(view.row).c_str(), t.rangeMs, t.focusMs,
                    t.filterMs, t.synthesisMs, t.postEffectsMs, t.totalMs(),
                    formatNumber(result.range.min).c_str(), formatNumber(result.range.max).c_str());
    }
    return 0;
}

} // namespace lf::tools
