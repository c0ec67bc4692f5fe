#pragma once
// What the commands that load a dataset and render it share: the DATASET argument, how to read the
// folder, how to choose the focus, which backend renders. Declared once here (CommandLine/Command.hpp)
// so every command spells, limits and documents them the same.
#include "Asset/LightFieldLoader.hpp"
#include "CommandLine/Command.hpp"
#include "Render/FocusSettings.hpp"
#include "Tools/RendererBackend.hpp"

#include <string>
#include <vector>

namespace lf::tools {

using cli::Command;
using cli::formatNumber;
using cli::Limits;
using cli::UsageError;

// DATASET: a light field folder or an .lfa asset, the first positional of every command that reads one.
void addDatasetArgument(Command& command, std::string& dataset);
// --flip-columns, --flip-rows, --range MIN,MAX as loader overrides. --range goes to the loader (not
// FocusSettings::range) so it is in the dataset's own units and sub-grids scale it like the folder's.
void addDatasetOptions(Command& command, LoadOptions& load);
// Every focus option (docs/cli.md "Focus", "Focus scan variants"), with `settings`' values as defaults;
// after parsing --focus implies --method blend and the settings are validated (lf::Error naming the field).
void addFocusOptions(Command& command, FocusSettings& settings);
// The same without --method, --focus and --dof (the renderer's fixed focus and depth of field): for commands
// whose views are always rendered per pixel and whose --focus and --dof mean something else (lightfield
// quilt).
void addPerPixelFocusOptions(Command& command, FocusSettings& settings);

struct BackendChoice {
    Backend backend = Backend::Gpu;
    DeviceChoice device = DeviceChoice::Auto;
};
// --backend and --device.
void addBackendOptions(Command& command, BackendChoice& choice);
// --device alone, for commands that always use the Vulkan device (compare, bench, the node's commands).
void addDeviceOption(Command& command, DeviceChoice& device);

// --view C,R, repeatable: continuous positions of the dataset grid.
void addViewOption(Command& command, std::vector<NovelView>& views, const std::string& help);

// The resolutions of a focus map relative to its output: 1, 1/2, 1/4, 1/8 as the divisor.
cli::NameTable<int> mapScaleNames();

// Throws lf::Error naming the grid when `view` lies outside it.
void requireInsideGrid(const NovelView& view, const GridMetadata& grid);

// True for a file that starts with the .lfa magic or is named *.lfa (so a damaged asset gets the
// reader's error, not the folder loader's).
bool isAssetFile(const std::string& path);

// Loads DATASET (a light field folder, or an .lfa asset decoded view by view) with a progress bar on
// stderr. For an .lfa only --range applies; the flips and camera overrides are usage errors.
LightField loadDataset(const std::string& folder, LoadOptions options);

} // namespace lf::tools
