#include "Tools/NodeOptions.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Node/LfaAssetSource.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ValueParsing.hpp"

#include <cmath>
#include <sstream>

namespace lf::tools {

void addNodeAssetOptions(ArgumentParser& parser) {
    parser.option("dataset", "PATH", "light field folder or cooked .lfa instead of the synthetic grid")
        .option("fov", "RAD", "capture field of view for a dataset without one")
        .option("d0", "PX", "zero-disparity offset for a dataset (d + d0 > 0 over its focus range)");
    addDatasetOptions(parser);
}

std::shared_ptr<node::AssetSource> loadNodeSource(const ParsedArguments& parsed) {
    if (const auto path = parsed.value("dataset")) {
        LoadOptions options = readLoadOptions(parsed);
        if (const auto fov = parsed.value("fov"))
            options.fovX = parseFloat("fov", *fov, 0.01f, 3.0f);
        if (const auto d0 = parsed.value("d0"))
            options.d0 = parseFloat("d0", *d0, -1000.0f, 1000.0f);
        if (lfa::looksLikeLfa(*path))
            return std::make_shared<node::LfaAssetSource>(*path, options);
        return std::make_shared<node::LightFieldSource>(loadDataset(*path, options), *path);
    }
    GridMetadata grid;
    grid.columns = grid.rows = 5;
    grid.width = grid.height = 256;
    grid.spacingX = grid.spacingY = 0.1;
    grid.fovX = 0.8;
    grid.d0 = 3.0;
    return std::make_shared<node::LightFieldSource>(
        makeSyntheticLightField(layeredScene(grid.width, grid.height), grid), nodeAssetName(parsed));
}

std::string nodeAssetName(const ParsedArguments& parsed) {
    return parsed.value("dataset").value_or("synthetic layered 5 x 5");
}

gpu::DevicePreference nodeDevicePreference(const ParsedArguments& parsed) {
    switch (readBackendChoice(parsed).device) {
    case DeviceChoice::Gpu:
        return gpu::DevicePreference::Gpu;
    case DeviceChoice::Cpu:
        return gpu::DevicePreference::Cpu;
    case DeviceChoice::Auto:
        break;
    }
    return gpu::DevicePreference::Auto;
}

glm::vec3 parseVector3(const std::string& option, const std::string& text) {
    glm::vec3 result;
    std::stringstream stream(text);
    std::string part;
    int count = 0;
    while (std::getline(stream, part, ',')) {
        if (count == 3)
            throw UsageError("--" + option + " expects X,Y,Z, got '" + text + "'");
        result[count++] = parseFloat(option, part, -1e6f, 1e6f);
    }
    if (count != 3)
        throw UsageError("--" + option + " expects X,Y,Z, got '" + text + "'");
    return result;
}

NodeSession openNodeSession(const ParsedArguments& parsed, node::DepthConvention depth, bool cellMaps) {
    NodeSession session;
    session.focus = readFocusSettings(parsed);
    if (session.focus.autoRange)
        throw UsageError("--auto-range: the node uses the asset's range; give --range to override it");
    const std::shared_ptr<node::AssetSource> source = loadNodeSource(parsed);
    session.grid = source->grid();
    session.width = session.grid.width;
    session.height = session.grid.height;
    if (const auto size = parsed.value("size"))
        std::tie(session.width, session.height) = parseSize("size", *size, 8192);

    node::RunnerOptions options;
    options.context.device = nodeDevicePreference(parsed);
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
