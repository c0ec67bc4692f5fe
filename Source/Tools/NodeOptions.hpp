#pragma once
// Options of the commands that drive the render-graph node (node-render, bench node): the asset they load,
// with the capture metadata the node needs, and the device.
#include "Core/Grid.hpp"
#include "Gpu/DeviceSelection.hpp"
#include "Node/AssetSource.hpp"
#include "Node/LightFieldNode.hpp"
#include "Runner/HostlessRunner.hpp"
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
// What node-render and bench node both set up: the asset (loadNodeSource), the output size (--size WxH,
// default the views' size), the focus options over the node's defaults, a hostless runner of that size and
// a compiled node holding the asset (with its per-cell focus maps when `cellMaps`). Members are destroyed
// asset first, runner last.
struct NodeSession {
    FocusSettings focus;
    GridMetadata grid;
    int width = 0;
    int height = 0;
    std::unique_ptr<node::HostlessRunner> runner;
    std::unique_ptr<node::LightFieldNode> node;
    std::shared_ptr<node::NodeAsset> asset;
};
NodeSession openNodeSession(const ParsedArguments& parsed, node::DepthConvention depth, bool cellMaps);

// The capture camera at the centre of the grid's central cell with the views' focal length in px, for an
// output of `width` x `height`.
node::Camera outputCaptureCamera(const NodeSession& session, float near, float far,
                                 node::DepthConvention depth);

// "X,Y,Z": three finite numbers.
glm::vec3 parseVector3(const std::string& option, const std::string& text);

} // namespace lf::tools
