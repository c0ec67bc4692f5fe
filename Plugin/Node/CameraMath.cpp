#include "Node/CameraMath.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

std::vector<glm::vec3> proxyCorners(const GridMetadata& grid, bool box, float marginCells, float boxDepth) {
    const float hx = float(0.5 * (grid.columns - 1 + 2.0 * marginCells) * grid.spacingX);
    const float hy = float(0.5 * (grid.rows - 1 + 2.0 * marginCells) * grid.spacingY);
    std::vector<glm::vec3> corners;
    for (float z : {0.0f, -boxDepth}) {
        corners.insert(corners.end(), {{-hx, -hy, z}, {hx, -hy, z}, {-hx, hy, z}, {hx, hy, z}});
        if (!box)
            break;
    }
    return corners;
}

ScreenRect screenRect(std::span<const glm::vec3> corners, const glm::mat4& assetToClip,
                      const ScreenRect& viewport) {
    float x0 = std::numeric_limits<float>::max(), y0 = x0;
    float x1 = -x0, y1 = -x0;
    for (const glm::vec3& corner : corners) {
        const glm::vec4 clip = assetToClip * glm::vec4(corner, 1.0f);
        if (clip.w <= 1e-6f)
            return viewport;
        const float px = float(viewport.x) + (clip.x / clip.w * 0.5f + 0.5f) * float(viewport.width);
        const float py = float(viewport.y) + (clip.y / clip.w * 0.5f + 0.5f) * float(viewport.height);
        x0 = std::min(x0, px);
        y0 = std::min(y0, py);
        x1 = std::max(x1, px);
        y1 = std::max(y1, py);
    }
    // One pixel of slack for the bilinear footprint of the map at the rectangle's border.
    const int left = std::max(viewport.x, int(std::floor(x0)) - 1);
    const int top = std::max(viewport.y, int(std::floor(y0)) - 1);
    const int right = std::min(viewport.x + viewport.width, int(std::ceil(x1)) + 1);
    const int bottom = std::min(viewport.y + viewport.height, int(std::ceil(y1)) + 1);
    return {left, top, right - left, bottom - top};
}

double viewDepthFromBuffer(const glm::mat4& projection, double bufferDepth) {
    // depth = (A·z + B) / (−z) with A = m[2][2], B = m[3][2]  ->  −z = B / (depth + A).
    const double a = projection[2][2];
    const double b = projection[3][2];
    return b / (bufferDepth + a);
}

} // namespace lf::node
