#include "PlacedAssets.hpp"

#include "Asset/LightFieldLoader.hpp"
#include "Core/Error.hpp"
#include "Scene/LightFieldExtension.hpp"

namespace lf::host {

std::string placementField(const scene::LightFieldPlacement& placement) {
    return "nodes[" + std::to_string(placement.node) + "].extensions." + scene::kLightFieldExtension;
}

LightField loadPlacedLightField(const scene::Scene& scene, const scene::LightFieldPlacement& placement) {
    try {
        std::error_code error;
        if (!std::filesystem::exists(placement.asset, error))
            fail("no such file or folder");
        if (!std::filesystem::is_directory(placement.asset, error))
            fail("'", placement.asset.extension().string(),
                 "' files cannot be read by this build (light field folders only)");
        return loadLightField(placement.asset);
    } catch (const Error& error) {
        fail(scene.source.string(), ": ", placementField(placement), ".asset '", placement.asset.string(),
             "': ", error.what());
    }
}

} // namespace lf::host
