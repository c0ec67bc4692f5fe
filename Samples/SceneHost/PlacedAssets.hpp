#pragma once
// Opening the light field assets a scene places: a light field folder (docs/datasets.md) or a cooked
// .lfa. A missing, unreadable or corrupt asset is an lf::Error naming the glTF file, the placement's field
// and the asset's own problem.
#include "Node/AssetSource.hpp"
#include "Scene/SceneModel.hpp"

#include <memory>
#include <string>

namespace lf::host {

// "nodes[12].extensions.LF_light_field" for the placement on node 12.
std::string placementField(const scene::LightFieldPlacement& placement);

// The placement's asset as a source of views for the node (a folder is decoded now, an .lfa opened and
// validated now and decoded view by view later).
std::shared_ptr<node::AssetSource> openPlacedAsset(const scene::Scene& scene,
                                                   const scene::LightFieldPlacement& placement);

// Runs `action`, turning any lf::Error into one that names the glTF file and the placement's asset field.
template <typename Action>
auto withPlacementContext(const scene::Scene& scene, const scene::LightFieldPlacement& placement,
                          Action action);

} // namespace lf::host

#include "PlacedAssets.inl"
