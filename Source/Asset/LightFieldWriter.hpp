#pragma once
// Writing a light field as a folder the loader reads back: {row}_{col}.png plus lightfield.json.
#include "Core/Grid.hpp"

#include <filesystem>

namespace lf {

// Creates `folder` if needed. Refuses a folder that is non-empty and holds no lightfield.json (it is
// not ours to overwrite). In an existing light field folder, {row}_{col}.png files outside the new
// grid are removed so the folder stays consistent. Each file is written atomically; the sidecar last.
// Views are stored in the DESIGN order, so the sidecar records no flips.
void writeLightFieldFolder(const std::filesystem::path& folder, const LightField& lightField);

} // namespace lf
