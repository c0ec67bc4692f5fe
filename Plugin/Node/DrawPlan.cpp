#include "Node/DrawPlan.hpp"

#include "Node/NodeAsset.hpp"
#include "Node/ViewSelection.hpp"

#include <algorithm>
#include <cmath>

namespace lf::node {

CameraState& InstanceState::camera(std::size_t index) {
    if (cameras.size() <= index)
        cameras.resize(index + 1);
    return cameras[index];
}

std::uint64_t InstanceState::focusMapBytes() const {
    std::uint64_t bytes = 0;
    for (const CameraState& state : cameras)
        bytes += state.focusMaps.bytes() + state.temporal.previous.bytes();
    return bytes;
}

std::uint64_t InstanceState::colourHistoryBytes() const {
    std::uint64_t bytes = 0;
    for (const CameraState& state : cameras)
        bytes += state.colourHistory.bytes();
    return bytes;
}

float boxDepthOf(const InstanceDesc& desc) {
    return desc.boxDepth > 0.0f ? desc.boxDepth
                                : float(desc.asset->grid().depthFromDisparity(desc.asset->range().min));
}

ProxyShape shapeOf(const InstanceDesc& desc) {
    return proxyShape(desc.asset->grid(), desc.proxy == ProxyKind::Box, desc.edges.marginCells,
                      boxDepthOf(desc));
}

ScreenRect viewportOf(const ViewTarget& view) {
    if (view.viewport.extent.width == 0 || view.viewport.extent.height == 0)
        return {0, 0, int(view.extent.width), int(view.extent.height)};
    return {view.viewport.offset.x, view.viewport.offset.y, int(view.viewport.extent.width),
            int(view.viewport.extent.height)};
}

RayReach rayReach(const InstanceDesc& desc, float hostFocal, float blockRadius) {
    const GridMetadata& grid = desc.asset->grid();
    const FocusRange& range = desc.asset->range();
    // As the shaders' depthOfDisparity: a disparity at or past −d0 lies (almost) at infinity.
    const auto depthOf = [&](double d) {
        return grid.spacingX * grid.focalLengthX() / std::max(d + grid.d0, 1e-6);
    };
    RayReach reach;
    reach.nearDepth = depthOf(range.max);
    reach.farDepth = depthOf(range.min);
    // The scan's taps reach a block radius (view px, in target px here) past a texel; a texel's centre lies
    // up to two map texels (a coarse one) past the rectangle.
    reach.marginPixels = blockRadius * hostFocal / float(grid.focalLengthX()) + 2.0f * desc.mapScale;
    reach.band = std::max(desc.edges.viewFadePixels, 1.0f);
    return reach;
}

namespace {

// The views the next frame's rays will need at constant camera motion, less those needed now.
std::vector<int> predictNextViews(const InstanceState& instance, const CameraState& state,
                                  const ViewTarget& view, const glm::mat4& modelView, const RayReach& reach,
                                  const std::vector<int>& needed) {
    if (!state.previousModelView)
        return {};
    const InstanceDesc& desc = instance.desc;
    const GridMetadata& grid = desc.asset->grid();
    const ScreenRect viewport = viewportOf(view);
    const glm::mat4 nextModelView = extrapolateView(*state.previousModelView, modelView);
    const glm::mat4 nextAssetToClip = view.camera.projection * nextModelView;
    const glm::vec4 nextCamera = glm::inverse(nextModelView) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec3 camera = glm::vec3(nextCamera) / nextCamera.w;
    const ScreenRect nextRect = proxyScreenRect(shapeOf(desc), nextAssetToClip, camera, viewport);
    if (nextRect.empty())
        return {};
    return viewsNotIn(viewsForRect(grid, glm::inverse(nextAssetToClip), camera, nextRect, viewport, reach),
                      needed);
}

} // namespace

std::optional<DrawItem> planDraw(InstanceState& instance, std::size_t camera, const ViewTarget& view,
                                 float blockRadius) {
    const InstanceDesc& desc = instance.desc;
    const NodeAsset& asset = *desc.asset;
    const GridMetadata& grid = asset.grid();
    const FocusRange& range = asset.range();
    const ScreenRect viewport = viewportOf(view);
    const glm::mat4 modelView = view.camera.view * desc.model;
    const glm::mat4 assetToClip = view.camera.projection * modelView;
    const float boxDepth = boxDepthOf(desc);
    const glm::vec4 position = glm::inverse(modelView) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec3 cameraAsset = glm::vec3(position) / position.w;
    ScreenRect rect = proxyScreenRect(shapeOf(desc), assetToClip, cameraAsset, viewport);
    if (rect.empty())
        return std::nullopt; // off-screen, behind the camera or seen from behind: no pass at all
    // The rectangle starts on the viewport's grid of the pyramid's coarse texels (two map texels), so that
    // those texels keep their places on the screen as the proxy's bounds move: where the bounds decided
    // them, a one-pixel move of an edge shifted every coarse texel of the map and with it the refinement's
    // starting points, inside the proxy too.
    const int coarse = std::max(1, int(std::lround(2.0f * desc.mapScale)));
    const int shiftX = (rect.x - viewport.x) % coarse, shiftY = (rect.y - viewport.y) % coarse;
    rect = {rect.x - shiftX, rect.y - shiftY, rect.width + shiftX, rect.height + shiftY};

    DrawItem item;
    item.instance = &instance;
    item.camera = camera;
    item.modelView = modelView;
    item.hostFocal = view.camera.projection[0][0] * 0.5f * float(viewport.width);
    item.rect = rect;
    const float scale = desc.mapScale;
    item.focus.mapWidth = int(std::ceil(float(rect.width) / scale));
    item.focus.mapHeight = int(std::ceil(float(rect.height) / scale));

    shader::ProxyRays& r = item.rays;
    r.clipToAsset = glm::inverse(assetToClip);
    r.assetToClip = assetToClip;
    r.camera = cameraAsset;
    r.boxDepth = boxDepth;
    r.viewportOrigin = {viewport.x, viewport.y};
    r.viewportSize = {viewport.width, viewport.height};
    r.rectOrigin = {rect.x, rect.y};
    r.gridSize = {grid.columns, grid.rows};
    r.viewSize = {grid.width, grid.height};
    r.spacing = {grid.spacingX, grid.spacingY};
    r.focalLength = float(grid.focalLengthX());
    r.d0 = float(grid.d0);
    r.rangeMin = range.min;
    r.rangeMax = range.max;
    r.rowRatio = float(grid.rowRatio());
    r.mapScale = scale;
    r.marginCells = desc.edges.marginCells;
    r.fadeCells = desc.edges.fadeCells;
    r.viewFadePixels = desc.edges.viewFadePixels;
    r.proxy = desc.proxy == ProxyKind::Box ? LF_NODE_PROXY_BOX : LF_NODE_PROXY_WINDOW;
    r.mapSize = {item.focus.mapWidth, item.focus.mapHeight};
    r.viewLevels = asset.viewLevelCount();

    const RayReach reach = rayReach(desc, item.hostFocal, blockRadius);
    item.views = viewsForRect(grid, r.clipToAsset, r.camera, rect, viewport, reach);
    item.nextViews = predictNextViews(instance, instance.camera(camera), view, modelView, reach, item.views);
    return item;
}

} // namespace lf::node
