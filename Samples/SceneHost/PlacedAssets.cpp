#include "PlacedAssets.hpp"

#include "Core/Error.hpp"
#include "Node/LfaAssetSource.hpp"
#include "Scene/LightFieldExtension.hpp"

namespace lf::host {

std::string placementField(const scene::LightFieldPlacement& placement) {
    return "nodes[" + std::to_string(placement.node) + "].extensions." + scene::kLightFieldExtension;
}

std::shared_ptr<node::AssetSource> openPlacedAsset(const scene::Scene& scene,
                                                   const scene::LightFieldPlacement& placement) {
    return withPlacementContext(scene, placement, [&]() -> std::shared_ptr<node::AssetSource> {
        std::error_code error;
        if (!std::filesystem::exists(placement.asset, error))
            fail(Errc::BadAsset, "no such file or folder");
        if (std::filesystem::is_directory(placement.asset, error))
            return std::make_shared<node::LightFieldSource>(node::loadFolderSource(placement.asset));
        return std::make_shared<node::LfaAssetSource>(placement.asset);
    });
}

} // namespace lf::host
