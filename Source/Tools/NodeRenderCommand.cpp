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
#include "Tools/ValueParsing.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>

namespace lf::tools {

namespace {

ArgumentParser nodeRenderParser() {
    ArgumentParser parser(
        "lightfield node-render", "--out FILE.png [--dataset DIR] [--eye X,Y,Z] [--target X,Y,Z] [options]",
        "Renders one frame of the node: the asset on a window or box proxy seen by a perspective camera at\n"
        "--eye looking at --target (asset space: metres, +Y up, the camera plane at z = 0, the scene at\n"
        "negative z). Without --eye: the capture camera at the centre of the central cell.");
    addNodeAssetOptions(parser);
    parser.option("out", "FILE", "PNG of the colour target")
        .option("depth-out", "FILE", "PFM of the depth buffer (depth-buffer values)")
        .option("proxy", "window|box", "proxy surface (default window)")
        .option("focus-mode", "live|precomputed|hybrid", "how the focus is found (default live)")
        .option("eye", "X,Y,Z", "camera position in asset space")
        .option("target", "X,Y,Z", "point the camera looks at (default 0,0,-2)")
        .option("fov-y", "RAD", "vertical field of view of the camera (default 0.9)")
        .option("size", "WxH", "output size (default: the view size)")
        .option("margin", "CELLS", "proxy extent beyond the outer views (default 0)")
        .option("fade", "CELLS", "edge fade outside the grid; 0 clamps (default 0)")
        .flag("reverse-z", "reverse-Z depth (near 1, far at infinity)");
    addFocusOptions(parser);
    parser.section("backend").option("device", "auto|gpu|cpu",
                                     "Vulkan device (default auto; LF_DEVICE overrides)");
    return parser;
}

} // namespace

int runNodeRender(std::span<const std::string> arguments) {
    const ArgumentParser parser = nodeRenderParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const auto out = parsed.value("out");
    if (!out)
        throw UsageError("'lightfield node-render' needs --out FILE.png");
    const node::ProxyKind proxy =
        parseChoice("proxy", parsed.value("proxy").value_or("window"), "window|box") == 0
            ? node::ProxyKind::Window
            : node::ProxyKind::Box;
    const int mode =
        parseChoice("focus-mode", parsed.value("focus-mode").value_or("live"), "live|precomputed|hybrid");
    const bool reverse = parsed.has("reverse-z");
    const node::DepthConvention convention =
        reverse ? node::DepthConvention::Reverse : node::DepthConvention::Standard;
    const NodeSession session = openNodeSession(parsed, convention, mode != 0);
    const FocusSettings& focus = session.focus;
    const int width = session.width, height = session.height;
    node::HostlessRunner& runner = *session.runner;
    node::LightFieldNode& lightFieldNode = *session.node;
    node::InstanceDesc desc;
    desc.asset = session.asset;
    desc.proxy = proxy;
    desc.focus = mode == 0   ? node::FocusMode::Live
                 : mode == 1 ? node::FocusMode::Precomputed
                             : node::FocusMode::Hybrid;
    desc.mapScale = float(focus.mapDivisor);
    if (const auto margin = parsed.value("margin"))
        desc.edges.marginCells = parseFloat("margin", *margin, 0.0f, 64.0f);
    if (const auto fade = parsed.value("fade"))
        desc.edges.fadeCells = parseFloat("fade", *fade, 0.0f, 64.0f);
    lightFieldNode.createInstance(desc);

    const float far = reverse ? INFINITY : 1000.0f;
    node::Camera camera;
    if (const auto eye = parsed.value("eye")) {
        const glm::vec3 target = parseVector3("target", parsed.value("target").value_or("0,0,-2"));
        const float fovY =
            parsed.has("fov-y") ? parseFloat("fov-y", *parsed.value("fov-y"), 0.01f, 3.0f) : 0.9f;
        camera.view = glm::lookAt(parseVector3("eye", *eye), target, glm::vec3(0.0f, 1.0f, 0.0f));
        camera.projection = node::perspective(fovY, float(width) / float(height), 0.01f, far, convention);
    } else {
        camera = outputCaptureCamera(session, 0.01f, reverse ? 1e9f : far, convention);
    }
    const node::RunnerView view{camera, {}};
    const node::RunnerFrame frame = runner.render(lightFieldNode, std::span(&view, 1));
    writePng(*out, frame.colour);
    if (const auto depthOut = parsed.value("depth-out"))
        writePfm(*depthOut, frame.depth);
    std::printf("wrote %s: %d x %d, %s proxy, %s focus, node %.2f ms on %s\n", out->c_str(), width, height,
                proxy == node::ProxyKind::Window ? "window" : "box",
                mode == 0   ? "live"
                : mode == 1 ? "precomputed"
                            : "hybrid",
                frame.nodeMs, runner.context().deviceName().c_str());
    return 0;
}

} // namespace lf::tools
