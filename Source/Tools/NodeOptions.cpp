#include "Tools/NodeOptions.hpp"

#include "Asset/FolderViewDepth.hpp"
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Node/LfaAssetSource.hpp"

#include <array>

namespace lf::tools {

namespace {
using namespace std::string_view_literals;
constexpr std::array kProxyNames{std::pair{node::ProxyKind::Window, "window"sv},
                                 std::pair{node::ProxyKind::Box, "box"sv}};
constexpr std::array kFocusModeNames{std::pair{node::FocusMode::Live, "live"sv},
                                     std::pair{node::FocusMode::Precomputed, "precomputed"sv},
                                     std::pair{node::FocusMode::Hybrid, "hybrid"sv}};

std::shared_ptr<node::AssetSource> loadNodeSource(const NodeSessionArguments& a) {
    if (a.dataset) {
        LoadOptions options = a.load;
        if (a.fov) {
            options.fovX = *a.fov;
        }
        if (a.d0) {
            options.d0 = *a.d0;
        }
        if (lfa::looksLikeLfa(*a.dataset)) {
            return std::make_shared<node::LfaAssetSource>(*a.dataset, options);
        }
        LightField lightField = loadDataset(*a.dataset, options);
        std::optional<ViewDisparityMaps> disparity = readFolderViewDisparity(*a.dataset, lightField.grid);
        return std::make_shared<node::LightFieldSource>(std::move(lightField), *a.dataset,
                                                        std::move(disparity));
    }
    GridMetadata grid;
    grid.columns = grid.rows = 5;
    grid.width = grid.height = 256;
    grid.spacingX = grid.spacingY = 0.1;
    grid.fovX = 0.8;
    grid.d0 = 3.0;
    return std::make_shared<node::LightFieldSource>(
        makeSyntheticLightField(layeredScene(grid.width, grid.height), grid), nodeAssetName(a));
}

} // namespace

cli::NameTable<node::ProxyKind> proxyNames() {
    return kProxyNames;
}

cli::NameTable<node::FocusMode> focusModeNames() {
    return kFocusModeNames;
}

void addNodeAssetOptions(Command& command, NodeSessionArguments& a) {
    command
        .optionalArgument("DATASET", a.dataset,
                          "light field folder or cooked .lfa (default: a synthetic grid)")
        .number("fov", "RAD", a.fov, {0.01, 3.0}, "capture field of view for a dataset without one")
        .number("d0", "PX", a.d0, {-1000.0, 1000.0},
                "zero-disparity offset for a dataset (d + d0 > 0 over its focus range)")
        .size("size", "WxH", a.width, a.height, {1, 8192}, "output size")
        .defaultText("the view size");
    addDatasetOptions(command, a.load);
}

void addNodeFocusAndDevice(Command& command, NodeSessionArguments& a) {
    addFocusOptions(command, a.focus);
    addDeviceOption(command.section("backend"), a.device);
    command.check([&a] {
        if (a.focus.autoRange) {
            throw UsageError("--auto-range: the node uses the asset's range; give --range to override it");
        }
    });
}

std::string nodeAssetName(const NodeSessionArguments& a) {
    return a.dataset.value_or("synthetic layered 5 x 5");
}

glm::vec3 parseVector3(const std::string& option, const std::string& text) {
    const std::vector<float> v = cli::parseFloatList(option, text, -1e6f, 1e6f);
    if (v.size() != 3) {
        throw UsageError("--" + option + " expects X,Y,Z, got '" + text + "'");
    }
    return {v[0], v[1], v[2]};
}

NodeSession openNodeSession(const NodeSessionArguments& a, node::DepthConvention depth, bool cellMaps) {
    NodeSession session;
    session.focus = a.focus;
    const std::shared_ptr<node::AssetSource> source = loadNodeSource(a);
    session.grid = source->grid();
    session.width = a.width > 0 ? a.width : session.grid.width;
    session.height = a.height > 0 ? a.height : session.grid.height;

    node::RunnerOptions options;
    options.context.device = a.device;
    options.width = std::uint32_t(session.width);
    options.height = std::uint32_t(session.height);
    options.depth = depth;
    session.runner = std::make_unique<node::HostlessRunner>(options);
    // The map scale is the instance's (mapScale) and the range the asset's; the rest is the node's live scan.
    node::NodeSettings settings;
    settings.focus = session.focus;
    settings.focus.mapDivisor = 1;
    settings.focus.range.reset();
    session.node =
        std::make_unique<node::LightFieldNode>(session.runner->hostVulkan(), gpu::LogCallback{}, settings);
    session.node->compile(session.runner->compileDesc());
    node::AssetOptions assetOptions;
    assetOptions.computeCellMaps = cellMaps;
    assetOptions.cellMapSettings = session.focus;
    assetOptions.range = session.focus.range;
    session.asset = session.node->createAsset(source, assetOptions);
    return session;
}

node::Camera outputCaptureCamera(const NodeSession& session, float near, float far,
                                 node::DepthConvention depth) {
    const GridMetadata& grid = session.grid;
    node::Camera camera = node::captureCamera(grid, 0.5f * float(grid.columns - 1),
                                              0.5f * float(grid.rows - 1), near, far, depth);
    // Same focal length in px as the views: the scale follows the output size.
    camera.projection[0][0] *= float(grid.width) / float(session.width);
    camera.projection[1][1] *= float(grid.height) / float(session.height);
    return camera;
}

} // namespace lf::tools
