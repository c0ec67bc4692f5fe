#pragma once
// Host cameras for the node: Vulkan clip space (x right, y down, depth 0..1 standard or 1..0 reversed),
// projection helpers, the capture camera of a grid position, and proxies' screen rectangles.
#include "Core/Grid.hpp"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace lf::node {

enum class DepthConvention {
    Standard, // near 0, far 1, depth test LESS
    Reverse,  // near 1, far 0 (far may be infinite), depth test GREATER
};

struct Camera {
    glm::mat4 view{1.0f};       // world -> camera (right-handed, looking along −Z, +Y up)
    glm::mat4 projection{1.0f}; // camera -> Vulkan clip space
};

// A symmetric perspective projection (vertical field of view in radians). Reverse-Z accepts far = infinity.
glm::mat4 perspective(float fovY, float aspect, float near, float far, DepthConvention depth);

// The camera that captured grid position (column, row): on the camera plane, capture orientation, the grid's
// field of view and view size, principal point shifted by d0 as the grid's views are. A window proxy seen by
// it reproduces the novel view `lightfield render` makes at that position.
Camera captureCamera(const GridMetadata& grid, float column, float row, float near, float far,
                     DepthConvention depth);

// Asset-space position of grid view (column, row) (DESIGN §3).
glm::vec3 viewPosition(const GridMetadata& grid, float column, float row);

// Pixel position (centres at .5) of an asset-space point (z < 0) in grid view (column, row), the pinhole
// model the node's shaders use (node_ray.glsl projectIntoView).
glm::dvec2 projectIntoView(const GridMetadata& grid, const glm::dvec3& point, double column, double row);

// The proxy's extent: the window quad (the grid's extent plus a margin) at z = 0, and for a box its depth.
struct ProxyShape {
    float halfWidth = 0.0f;  // m, asset space
    float halfHeight = 0.0f; //
    bool box = false;
    float depth = 0.0f; // m behind the plane (box)
};
ProxyShape proxyShape(const GridMetadata& grid, bool box, float marginCells, float boxDepth);

struct ScreenRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
};

// The target-pixel bounding rectangle of the pixels whose rays can meet the proxy, clipped to the viewport:
// the proxy's faces, each clipped to the part in front of the camera (clip w > 0) and to the part a ray
// heading into the scene can reach (asset z below the camera's: the shaders take no other ray), projected.
// Tight for any pose (a proxy partly behind the camera, a rotated camera, a camera inside the box), and
// empty when no pixel can show it: off-screen, behind the camera, or a window seen from behind.
ScreenRect proxyScreenRect(const ProxyShape& proxy, const glm::mat4& assetToClip,
                           const glm::vec3& cameraAsset, const ScreenRect& viewport);

// View-space distance along −Z of a depth-buffer value (inverse of the projection's depth mapping).
double viewDepthFromBuffer(const glm::mat4& projection, double bufferDepth);

} // namespace lf::node
