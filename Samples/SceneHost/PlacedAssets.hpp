#pragma once
// Loading the light field assets a scene places: a light field folder (docs/datasets.md) or a cooked .lfa.
// A missing, unreadable or corrupt asset is an lf::Error naming the glTF file, the placement's field and
// the asset's own problem.
#include "Core/Grid.hpp"
#include "Scene/SceneModel.hpp"

#include <memory>
#include <string>

namespace lf::host {

// "nodes[12].extensions.LF_light_field" for the placement on node 12.
std::string placementField(const scene::LightFieldPlacement& placement);

// Decodes the placement's asset (every view), or throws naming the file and the field.
LightField loadPlacedLightField(const scene::Scene& scene, const scene::LightFieldPlacement& placement);

} // namespace lf::host
