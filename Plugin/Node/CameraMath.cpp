#include "Node/CameraMath.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace lf::node {

namespace {

// Fills the depth rows of a projection whose w is −z_view.
void setDepthRows(glm::mat4& m, float near, float far, DepthConvention depth) {
    if (depth == DepthConvention::Standard) {
        if (!std::isfinite(far))
            fail(Errc::InvalidArgument, "a standard-depth projection needs a finite far plane");
        m[2][2] = far / (near - far);
        m[3][2] = near * far / (near - far);
    } else if (std::isinf(far)) {
        m[2][2] = 0.0f;
        m[3][2] = near;
    } else {
        m[2][2] = near / (far - near);
        m[3][2] = near * far / (far - near);
    }
    m[2][3] = -1.0f;
}

} // namespace

glm::mat4 perspective(float fovY, float aspect, float near, float far, DepthConvention depth) {
    if (!(fovY > 0.0f && fovY < 3.14f) || !(aspect > 0.0f) || !(near > 0.0f) || !(far > near))
        fail(Errc::InvalidArgument, "perspective: field of view ", fovY, " rad, aspect ", aspect, ", near ",
             near, ", far ", far, " (needs 0 < fov < pi, aspect > 0, 0 < near < far)");
    const float f = 1.0f / std::tan(0.5f * fovY);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = -f; // Vulkan clip space: y down
    setDepthRows(m, near, far, depth);
    return m;
}

glm::vec3 viewPosition(const GridMetadata& grid, float column, float row) {
    return {float((column - 0.5 * (grid.columns - 1)) * grid.spacingX),
            float(-(row - 0.5 * (grid.rows - 1)) * grid.spacingY), 0.0f};
}

Camera captureCamera(const GridMetadata& grid, float column, float row, float near, float far,
                     DepthConvention depth) {
    const double fx = grid.focalLengthX();
    if (fx <= 0.0)
        fail(Errc::InvalidArgument, "captureCamera: the grid has no field of view (fovX)");
    const double dc = column - 0.5 * (grid.columns - 1);
    const double dr = row - 0.5 * (grid.rows - 1);
    const double cx = 0.5 * grid.width + grid.d0 * dc;
    const double cy = 0.5 * grid.height + grid.d0 * grid.rowRatio() * dr;
    Camera camera;
    camera.view = glm::mat4(1.0f);
    camera.view[3] = glm::vec4(-viewPosition(grid, column, row), 1.0f);
    glm::mat4 m(0.0f);
    m[0][0] = float(2.0 * fx / grid.width);
    m[1][1] = float(-2.0 * fx / grid.height);
    // u = cx + fx·x/(−z): the principal point offset multiplies w = −z.
    m[2][0] = float(-(2.0 * cx / grid.width - 1.0));
    m[2][1] = float(-(2.0 * cy / grid.height - 1.0));
    if (!(near > 0.0f) || !(far > near))
        fail(Errc::InvalidArgument, "captureCamera: near ", near, " and far ", far, " need 0 < near < far");
    setDepthRows(m, near, far, depth);
    camera.projection = m;
    return camera;
}

glm::dvec2 projectIntoView(const GridMetadata& grid, const glm::dvec3& point, double column, double row) {
    const double z = std::max(-point.z, 1e-9);
    const double dc = column - 0.5 * (grid.columns - 1);
    const double dr = row - 0.5 * (grid.rows - 1);
    const glm::dvec2 camera(dc * grid.spacingX, -dr * grid.spacingY);
    const glm::dvec2 principal =
        0.5 * glm::dvec2(grid.width, grid.height) + grid.d0 * glm::dvec2(dc, grid.rowRatio() * dr);
    return principal + grid.focalLengthX() * glm::dvec2(point.x - camera.x, camera.y - point.y) / z;
}

ProxyShape proxyShape(const GridMetadata& grid, bool box, float marginCells, float boxDepth) {
    ProxyShape shape;
    shape.halfWidth = float(0.5 * (grid.columns - 1 + 2.0 * marginCells) * grid.spacingX);
    shape.halfHeight = float(0.5 * (grid.rows - 1 + 2.0 * marginCells) * grid.spacingY);
    shape.box = box;
    shape.depth = box ? boxDepth : 0.0f;
    return shape;
}

namespace {

using Polygon = std::vector<glm::dvec3>;

// The part of a convex polygon (asset-space points or homogeneous clip-space ones) where dot(plane, p) > 0,
// p extended by w = 1 in asset space (Sutherland-Hodgman, one plane).
template <typename Point>
std::vector<Point> clipPolygon(const std::vector<Point>& polygon, const glm::dvec4& plane) {
    std::vector<Point> kept;
    const auto side = [&](const Point& p) {
        if constexpr (std::is_same_v<Point, glm::dvec3>)
            return glm::dot(plane, glm::dvec4(p, 1.0));
        else
            return glm::dot(plane, p);
    };
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Point& a = polygon[i];
        const Point& b = polygon[(i + 1) % polygon.size()];
        const double sa = side(a);
        const double sb = side(b);
        if (sa > 0.0)
            kept.push_back(a);
        if ((sa > 0.0) != (sb > 0.0))
            kept.push_back(a + (b - a) * (sa / (sa - sb)));
    }
    return kept;
}

// The window quad, or the box's six faces.
std::vector<Polygon> proxyFaces(const ProxyShape& proxy) {
    const double x = proxy.halfWidth, y = proxy.halfHeight, z = -double(proxy.depth);
    const Polygon front{{-x, -y, 0.0}, {x, -y, 0.0}, {x, y, 0.0}, {-x, y, 0.0}};
    if (!proxy.box)
        return {front};
    return {front,
            {{-x, -y, z}, {-x, y, z}, {x, y, z}, {x, -y, z}},
            {{-x, -y, 0.0}, {-x, y, 0.0}, {-x, y, z}, {-x, -y, z}},
            {{x, -y, 0.0}, {x, -y, z}, {x, y, z}, {x, y, 0.0}},
            {{-x, -y, 0.0}, {-x, -y, z}, {x, -y, z}, {x, -y, 0.0}},
            {{-x, y, 0.0}, {x, y, 0.0}, {x, y, z}, {-x, y, z}}};
}

} // namespace

ScreenRect proxyScreenRect(const ProxyShape& proxy, const glm::mat4& assetToClip,
                           const glm::vec3& cameraAsset, const ScreenRect& viewport) {
    // A camera on the window's plane, inside it (a capture camera): every ray into the scene meets the window
    // where it starts, so every pixel whose ray heads into the scene is covered (the quad itself projects to
    // a line).
    if (!proxy.box && std::abs(cameraAsset.z) <= 1e-6f && std::abs(cameraAsset.x) <= proxy.halfWidth &&
        std::abs(cameraAsset.y) <= proxy.halfHeight)
        return viewport;
    const glm::dmat4 m(assetToClip);
    // Rays into the scene reach only points below the camera's z (the shaders take no other ray); of those,
    // the part inside the view frustum's sides and in front of the camera (clip space: |x|, |y| <= w, w > 0)
    // is what the screen shows, so its bounds are the bounds of the covered pixels.
    const glm::dvec4 reachable(0.0, 0.0, -1.0, double(cameraAsset.z) + 1e-6);
    const glm::dvec4 frustum[] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1}};
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Polygon& face : proxyFaces(proxy)) {
        std::vector<glm::dvec4> clipped;
        for (const glm::dvec3& p : clipPolygon(face, reachable))
            clipped.push_back(m * glm::dvec4(p, 1.0));
        for (const glm::dvec4& plane : frustum)
            clipped = clipPolygon(clipped, plane);
        for (const glm::dvec4& clip : clipped) {
            const double w = std::max(clip.w, 1e-12);
            // Relative to the viewport until rounded, so a camera's rectangle does not depend on where its
            // viewport lies in the target (a quilt's tile and the camera alone round alike).
            x0 = std::min(x0, (clip.x / w * 0.5 + 0.5) * viewport.width);
            x1 = std::max(x1, (clip.x / w * 0.5 + 0.5) * viewport.width);
            y0 = std::min(y0, (clip.y / w * 0.5 + 0.5) * viewport.height);
            y1 = std::max(y1, (clip.y / w * 0.5 + 0.5) * viewport.height);
        }
    }
    if (!(x1 >= x0 && y1 >= y0))
        return {}; // nothing of the proxy is in front of the camera and reachable
    // No slack beyond the covered pixels: every read of the focus map clamps to its edge, and a texel past
    // the proxy's edge is scanned along a ray that misses the proxy and meets the plane outside the grid,
    // where each hypothesis looks for the views that saw its point: without the slack the far dolly's
    // frames cost up to a quarter less (docs/benchmarks.md, "Issue 11, session 11").
    const auto bound = [](double value, int lo, int hi) {
        return int(std::clamp(value, double(lo), double(hi)));
    };
    const int left = bound(std::floor(x0), 0, viewport.width);
    const int top = bound(std::floor(y0), 0, viewport.height);
    const int right = bound(std::ceil(x1), 0, viewport.width);
    const int bottom = bound(std::ceil(y1), 0, viewport.height);
    return {viewport.x + left, viewport.y + top, right - left, bottom - top};
}

double viewDepthFromBuffer(const glm::mat4& projection, double bufferDepth) {
    // depth = (A·z + B) / (−z) with A = m[2][2], B = m[3][2]  ->  −z = B / (depth + A).
    const double a = projection[2][2];
    const double b = projection[3][2];
    return b / (bufferDepth + a);
}

} // namespace lf::node
