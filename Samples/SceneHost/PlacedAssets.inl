// Template part of PlacedAssets.hpp.
#include "Core/Error.hpp"

namespace lf::host {

template <typename Action>
auto withPlacementContext(const scene::Scene& scene, const scene::LightFieldPlacement& placement,
                          Action action) {
    try {
        return action();
    } catch (const Error& error) {
        fail(error.category(), scene.source.string(), ": ", placementField(placement), ".asset '",
             placement.asset.string(), "': ", error.what());
    }
}

} // namespace lf::host
