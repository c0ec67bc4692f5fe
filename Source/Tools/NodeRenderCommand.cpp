// lightfield node-render: one frame of the render-graph node on the hostless runner — an asset on a window or
// box proxy seen by any perspective camera — written as a PNG (and the depth buffer as PFM). The same node
// an engine drives (docs/node.md); handy for looking at proxies, focus modes and cameras.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Node/LightFieldNode.hpp"
#include "Runner/HostlessRunner.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/NodeOptions.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>

namespace lf::tools {

namespace {

struct NodeRenderArguments {
    NodeSessionArguments session;
    std::string out;
    std::optional<std::string> depthOut;
    node::ProxyKind proxy = node::ProxyKind::Window;
    node::FocusMode focusMode = node::FocusMode::Live;
    std::optional<glm::vec3> eye;
    glm::vec3 target{0.0f, 0.0f, -2.0f};
    float fovY = 0.9f;
    node::EdgeOptions edges;
    bool reverseZ = false;
};

Command declare(NodeRenderArguments& a) {
    Command command(
        "lightfield node-render", "one frame of the render node: a proxy seen by a camera",
        "Renders one frame of the node: the asset on a window or box proxy seen by a perspective camera at\n"
        "--eye looking at --target (asset space: metres, +Y up, the camera plane at z = 0, the scene at\n"
        "negative z). Without --eye: the capture camera at the centre of the central cell.");
    addNodeAssetOptions(command, a.session);
    command.section("frame")
        .outputFile("out", a.out, "PNG of the colour target")
        .required()
        .outputFile("depth-out", a.depthOut, "PFM of the depth buffer (depth-buffer values)")
        .choice("proxy", a.proxy, proxyNames(), "proxy surface")
        .choice("focus-mode", a.focusMode, focusModeNames(), "how the focus is found")
        .value(
            "eye", "X,Y,Z", a.eye, [](const std::string& text) { return parseVector3("eye", text); },
            "camera position in asset space")
        .value(
            "target", "X,Y,Z", a.target, [](const std::string& text) { return parseVector3("target", text); },
            "point the camera looks at")
        .defaultText("0,0,-2")
        .number("fov-y", "RAD", a.fovY, {0.01, 3.0}, "vertical field of view of the camera")
        .number("margin", "CELLS", a.edges.marginCells, {0.0, 64.0}, "proxy extent beyond the outer views")
        .number("fade", "CELLS", a.edges.fadeCells, {0.0, 64.0}, "edge fade outside the grid; 0 clamps")
        .flag("reverse-z", a.reverseZ, "reverse-Z depth (near 1, far at infinity)");
    addNodeFocusAndDevice(command, a.session);
    return command;
}

int run(const NodeRenderArguments& a) {
    const node::DepthConvention convention =
        a.reverseZ ? node::DepthConvention::Reverse : node::DepthConvention::Standard;
    const NodeSession session = openNodeSession(a.session, convention, a.focusMode != node::FocusMode::Live);
    const int width = session.width, height = session.height;
    node::HostlessRunner& runner = *session.runner;
    node::LightFieldNode& lightFieldNode = *session.node;
    node::InstanceDesc desc;
    desc.asset = session.asset;
    desc.proxy = a.proxy;
    desc.focus = a.focusMode;
    desc.mapScale = float(session.focus.mapDivisor);
    desc.edges = a.edges;
    lightFieldNode.createInstance(desc);

    const float far = a.reverseZ ? INFINITY : 1000.0f;
    node::Camera camera;
    if (a.eye) {
        camera.view = glm::lookAt(*a.eye, a.target, glm::vec3(0.0f, 1.0f, 0.0f));
        camera.projection = node::perspective(a.fovY, float(width) / float(height), 0.01f, far, convention);
    } else {
        camera = outputCaptureCamera(session, 0.01f, a.reverseZ ? 1e9f : far, convention);
    }
    const node::RunnerView view{camera, {}};
    const node::RunnerFrame frame = runner.render(lightFieldNode, std::span(&view, 1));
    writePng(a.out, frame.colour);
    if (a.depthOut) {
        writePfm(*a.depthOut, frame.depth);
    }
    std::printf("wrote %s: %d x %d, %s proxy, %s focus, node %.2f ms on %s\n", a.out.c_str(), width, height,
                cli::detail::nameOf(proxyNames(), a.proxy).c_str(),
                cli::detail::nameOf(focusModeNames(), a.focusMode).c_str(), frame.nodeMs,
                runner.context().deviceName().c_str());
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> nodeRenderCommand() {
    return std::make_unique<cli::DeclaredCommand<NodeRenderArguments>>(declare, run);
}

} // namespace lf::tools
