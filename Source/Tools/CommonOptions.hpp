#pragma once
// Options shared by the commands that load a dataset and render it: how to read the folder, how to
// choose the focus, which backend renders. Declared once here so every command spells them the same.
#include "Asset/LightFieldLoader.hpp"
#include "Render/FocusSettings.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/RendererBackend.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lf::tools {

// --flip-columns, --flip-rows, --range MIN,MAX.
void addDatasetOptions(ArgumentParser& parser);
// --method, --focus, --auto-range, --hypotheses, --views, --block, --radius, --saddle, --border, --median,
// --map-scale.
void addFocusOptions(ArgumentParser& parser);
// --backend, --device.
void addBackendOptions(ArgumentParser& parser);

// The dataset options as loader overrides. --range goes to the loader (not FocusSettings::range) so it
// is in the dataset's own units and sub-grids scale it like a range read from the folder.
LoadOptions readLoadOptions(const ParsedArguments& arguments);
// The focus options over the defaults; validated (throws lf::Error naming the field).
FocusSettings readFocusSettings(const ParsedArguments& arguments);

struct BackendChoice {
    Backend backend = Backend::Gpu;
    DeviceChoice device = DeviceChoice::Auto;
};
BackendChoice readBackendChoice(const ParsedArguments& arguments);

// The --json FILE of a command that writes a report, checked before the work so a long run never ends
// at an unwritable destination: UsageError when empty, lf::Error when its folder does not exist.
std::optional<std::string> readJsonPath(const ParsedArguments& arguments);

// Throws lf::Error naming the grid when `view` lies outside it.
void requireInsideGrid(const NovelView& view, const GridMetadata& grid);
// Every --view C,R given, in order (empty when none).
std::vector<NovelView> readViews(const ParsedArguments& arguments);

// True for a file that starts with the .lfa magic or is named *.lfa (so a damaged asset gets the
// reader's error, not the folder loader's).
bool isAssetFile(const std::string& path);

// Loads DATASET (a light field folder, or an .lfa asset decoded view by view) with a progress bar on
// stderr. For an .lfa only --range applies; the flips and camera overrides are usage errors.
LightField loadDataset(const std::string& folder, LoadOptions options);

const char* methodName(FocusMethod method);
const char* blockName(BlockPattern block);

} // namespace lf::tools
