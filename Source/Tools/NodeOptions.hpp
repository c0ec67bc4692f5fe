#pragma once
// Options of the commands that drive the render-graph node (node-render, bench node): the asset they load,
// with the capture metadata the node needs, and the device.
#include "Core/Grid.hpp"
#include "Gpu/DeviceSelection.hpp"
#include "Node/AssetSource.hpp"
#include "Tools/ArgumentParser.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace lf::tools {

// --dataset PATH, --fov RAD, --d0 PX (plus the dataset options of CommonOptions).
void addNodeAssetOptions(ArgumentParser& parser);
// The --dataset folder or cooked .lfa (views through its view cache, its stored focus maps) with the
// overrides, or without --dataset the synthetic layered 5 x 5 grid of 256 x 256 views (0.1 m spacing,
// 0.8 rad field of view, d0 = 3).
std::shared_ptr<node::AssetSource> loadNodeSource(const ParsedArguments& parsed);
// A name for messages and reports: the folder, or "synthetic layered 5 x 5".
std::string nodeAssetName(const ParsedArguments& parsed);
// --device auto|gpu|cpu as a device preference.
gpu::DevicePreference nodeDevicePreference(const ParsedArguments& parsed);
// "X,Y,Z": three finite numbers.
glm::vec3 parseVector3(const std::string& option, const std::string& text);

} // namespace lf::tools
