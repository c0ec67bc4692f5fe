// lightfield render: novel views at continuous positions of the dataset grid, with their focus maps.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

namespace lf::tools {

namespace fs = std::filesystem;

namespace {

struct RenderArguments {
    std::string dataset;
    std::vector<NovelView> views;
    std::string out;
    LoadOptions load;
    FocusSettings focus;
    BackendChoice backend;
};

Command declare(RenderArguments& a) {
    Command command(
        "lightfield render", "render novel views and their focus maps",
        "Renders novel views of a light field at continuous grid positions and writes, per view,\n"
        "view_C_R.png (the view), focus_C_R.pfm (the focus map, disparity in px) and\n"
        "focus_C_R.png (the map in false colour over the scan range).");
    addDatasetArgument(command, a.dataset);
    addViewOption(command, a.views, "grid position, column then row, e.g. 3.5,2 (0,0 is the top-left view)");
    command.required().text("out", "DIR", a.out, "output folder, created when missing").required();
    addDatasetOptions(command, a.load);
    addFocusOptions(command, a.focus);
    addBackendOptions(command, a.backend);
    return command;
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

int run(const RenderArguments& a) {
    const LightField lightField = loadDataset(a.dataset, a.load);
    for (const NovelView& view : a.views) {
        requireInsideGrid(view, lightField.grid);
    }
    const fs::path folder(a.out);
    prepareOutputFolder(folder);

    RendererBackend backend(a.backend.backend, a.backend.device);
    const std::unique_ptr<Renderer> renderer = backend.create(lightField);
    std::printf("backend %s: %s\n", backendName(backend.backend()), backend.deviceName().c_str());
    for (const NovelView& view : a.views) {
        const RenderResult result = renderer->render(view, a.focus);
        const std::string suffix = formatNumber(view.column) + "_" + formatNumber(view.row);
        const ImageF map = expandedMap(result.focusMap, lightField.grid, a.focus.mapDivisor);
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

} // namespace

std::unique_ptr<cli::Subcommand> renderCommand() {
    return std::make_unique<cli::DeclaredCommand<RenderArguments>>(declare, run);
}

} // namespace lf::tools
