#pragma once
// Options of the commands that drive the render-graph node (node-render, bench node): the asset they load,
// with the capture metadata the node needs, the output size, the live focus and the device.
#include "Core/Grid.hpp"
#include "Node/AssetSource.hpp"
#include "Node/LightFieldNode.hpp"
#include "Runner/HostlessRunner.hpp"
#include "Tools/CommonOptions.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>

namespace lf::tools {

// The spellings of the node's proxies and focus modes (--proxy, --focus-mode, reports).
cli::NameTable<node::ProxyKind> proxyNames();
cli::NameTable<node::FocusMode> focusModeNames();

struct NodeSessionArguments {
    std::optional<std::string> dataset; // [DATASET]; the synthetic grid without it
    LoadOptions load;
    std::optional<float> fov; // read as float, as the tool always has
    std::optional<float> d0;
    int width = 0; // --size; 0 x 0 = the views' size
    int height = 0;
    FocusSettings focus; // the node's live scan
    DeviceChoice device = DeviceChoice::Auto;
};
// [DATASET] (a light field folder or a cooked .lfa; without it the synthetic layered 5 x 5 grid of
// 256 x 256 views: 0.1 m spacing, 0.8 rad field of view, d0 = 3), --fov, --d0, the dataset options and
// --size. The focus options and --device are declared by addNodeFocusAndDevice, after the command's own.
void addNodeAssetOptions(Command& command, NodeSessionArguments& arguments);
void addNodeFocusAndDevice(Command& command, NodeSessionArguments& arguments);

// A name for messages and reports: the dataset, or "synthetic layered 5 x 5".
std::string nodeAssetName(const NodeSessionArguments& arguments);

// What node-render and bench node both set up: the asset, the output size, a hostless runner of that size
// and a compiled node holding the asset (with its per-cell focus maps when `cellMaps`). Members are
// destroyed asset first, runner last.
struct NodeSession {
    FocusSettings focus;
    GridMetadata grid;
    int width = 0;
    int height = 0;
    std::unique_ptr<node::HostlessRunner> runner;
    std::unique_ptr<node::LightFieldNode> node;
    std::shared_ptr<node::NodeAsset> asset;
};
NodeSession openNodeSession(const NodeSessionArguments& arguments, node::DepthConvention depth,
                            bool cellMaps);

// The capture camera at the centre of the grid's central cell with the views' focal length in px, for an
// output of `width` x `height`.
node::Camera outputCaptureCamera(const NodeSession& session, float near, float far,
                                 node::DepthConvention depth);

// "X,Y,Z": three finite numbers.
glm::vec3 parseVector3(const std::string& option, const std::string& text);

} // namespace lf::tools
