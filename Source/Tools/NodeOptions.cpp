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

} // namespace lf::tools
