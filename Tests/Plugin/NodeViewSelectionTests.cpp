// The views a frame needs (issue 11 item 3 with streaming): where a cell's views did not see a ray's point,
// the shaders slide the cell into views that did (node_ray.glsl apertureOf / seeingCorner), so the views a
// streamed asset holds must include every view a slide can reach, not only the cells' corners. Checked on the
// CPU against a copy of the shaders' slide, ray by ray and depth by depth, over a few hundred poses.
#include "Node/CameraMath.hpp"
#include "Node/ViewSelection.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace lf::test {
namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 64;

GridMetadata selectionGrid() {
    GridMetadata grid;
    grid.columns = 7;
    grid.rows = 5;
    grid.width = 64;
    grid.height = 48;
    grid.spacingX = 0.05;
    grid.spacingY = 0.04;
    grid.fovX = 0.8;
    grid.d0 = 2.0;
    grid.focusRange = FocusRange{-1.5f, 4.0f};
    return grid;
}

// node_ray.glsl's captured aperture along both axes: the continuous index span [lo, hi] of the views that see
// p at least `band` px inside their image.
struct Aperture {
    glm::dvec2 lo, hi;
};

Aperture apertureOf(const GridMetadata& grid, const glm::dvec3& p, double band) {
    const double z = std::max(-p.z, 1e-9);
    const double f = grid.focalLengthX();
    const double d = grid.spacingX * f / z - grid.d0;
    const glm::dvec2 centre(0.5 * (grid.columns - 1), 0.5 * (grid.rows - 1));
    const glm::dvec2 size(grid.width, grid.height);
    const glm::dvec2 at0 = 0.5 * size + f * glm::dvec2(p.x, -p.y) / z;
    const glm::dvec2 slope = -d * glm::dvec2(1.0, grid.rowRatio());
    Aperture a{glm::dvec2(0.0), glm::dvec2(grid.columns - 1, grid.rows - 1)};
    for (int k = 0; k < 2; ++k) {
        if (std::abs(slope[k]) < 1e-6) {
            if (at0[k] < band || at0[k] > size[k] - band)
                a.lo[k] = 1e9;
            continue;
        }
        const double e0 = (band - at0[k]) / slope[k], e1 = (size[k] - band - at0[k]) / slope[k];
        a.lo[k] = std::max(a.lo[k], std::min(e0, e1) + centre[k]);
        a.hi[k] = std::min(a.hi[k], std::max(e0, e1) + centre[k]);
    }
    return a;
}

// node_ray.glsl slideIntoAperture.
bool slide(double index, double lower, double lo, double hi, double& slid) {
    lo = std::ceil(lo - 1e-4);
    hi = std::floor(hi + 1e-4);
    slid = hi - lo >= 1.0 ? index - lower + std::clamp(lower, lo, hi - 1.0) : std::clamp(index, lo, hi);
    return lo <= hi;
}

} // namespace

TEST_CASE("The views a frame needs hold every view the shaders slide a cell into", "[node]") {
    const GridMetadata grid = selectionGrid();
    const FocusRange range = *grid.focusRange;
    const double f = grid.focalLengthX();
    const auto depthOf = [&](double d) {
        return grid.spacingX * f / std::max(d + grid.d0, 1e-6);
    };
    std::mt19937 random(12);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const node::ScreenRect viewport{0, 0, kWidth, kHeight};
    int poses = 0, fewer = 0, slidBeyondCells = 0;
    for (int i = 0; i < 160; ++i) {
        const bool box = i % 2 == 1;
        const node::ProxyShape proxy = node::proxyShape(grid, box, 0.5f, float(depthOf(range.min)));
        // Capture-like cameras on the plane looking straight in, with their own or a wider field of view,
        // and cameras anywhere in front of (or inside) the proxy looking into it.
        const bool onPlane = i % 4 == 0;
        const glm::vec3 eye =
            onPlane ? glm::vec3(0.18f * unit(random), 0.1f * unit(random), 0.0f)
                    : glm::vec3(0.5f * unit(random), 0.4f * unit(random), 0.6f * unit(random) + 0.3f);
        const glm::vec3 forward =
            onPlane ? glm::vec3(0.0f, 0.0f, -1.0f)
                    : glm::normalize(glm::vec3(0.6f * unit(random), 0.6f * unit(random), -1.0f));
        const glm::mat4 view = glm::lookAt(eye, eye + forward, glm::vec3(0.0f, 1.0f, 0.0f));
        const float fovY = onPlane ? 0.6f + 0.3f * unit(random) : 0.9f + 0.3f * unit(random);
        const glm::mat4 assetToClip =
            node::perspective(fovY, float(kWidth) / kHeight, 0.01f, 50.0f, node::DepthConvention::Standard) *
            view;
        const node::ScreenRect rect = node::proxyScreenRect(proxy, assetToClip, eye, viewport);
        if (rect.empty())
            continue;
        const float band = i % 3 == 0 ? 4.0f : 1.0f;
        const node::RayReach reach{depthOf(range.max), depthOf(range.min), 2.0f, band};
        const glm::mat4 clipToAsset = glm::inverse(assetToClip);
        const std::vector<int> views = node::viewsForRect(grid, clipToAsset, eye, rect, viewport, reach);
        const std::set<int> held(views.begin(), views.end());
        std::set<int> cells;
        bool missing = false;
        // Rays over the rectangle (and the reach's margin), points over the focus range.
        for (int sy = 0; sy <= 12 && !missing; ++sy) {
            for (int sx = 0; sx <= 12 && !missing; ++sx) {
                const double px =
                    double(rect.x) - reach.marginPixels + (rect.width + 2.0 * reach.marginPixels) * sx / 12.0;
                const double py = double(rect.y) - reach.marginPixels +
                                  (rect.height + 2.0 * reach.marginPixels) * sy / 12.0;
                const glm::dvec2 ndc(px / kWidth * 2.0 - 1.0, py / kHeight * 2.0 - 1.0);
                const glm::dvec4 q = glm::dmat4(clipToAsset) * glm::dvec4(ndc, 0.5, 1.0);
                const glm::dvec3 camera(eye);
                const glm::dvec3 direction = (glm::dvec3(q) - camera * q.w) * (q.w < 0.0 ? -1.0 : 1.0);
                if (direction.z >= -1e-12)
                    continue;
                const glm::dvec3 hit = camera + direction * (-camera.z / direction.z);
                const glm::dvec2 position(hit.x / grid.spacingX + 0.5 * (grid.columns - 1),
                                          -hit.y / grid.spacingY + 0.5 * (grid.rows - 1));
                const glm::dvec2 counts(grid.columns, grid.rows);
                const glm::dvec2 lower =
                    glm::min(glm::floor(glm::clamp(position, glm::dvec2(0.0), counts - 1.0)), counts - 2.0);
                for (int k = 0; k <= 24; ++k) {
                    const double d = range.min + double(range.max - range.min) * k / 24.0;
                    const double depth = depthOf(d);
                    if (depth < -camera.z)
                        continue; // behind the camera
                    const glm::dvec3 p = camera + direction * ((-depth - camera.z) / direction.z);
                    const Aperture a = apertureOf(grid, p, band);
                    for (int corner = 0; corner < 4; ++corner) {
                        const glm::dvec2 own = lower + glm::dvec2(corner & 1, corner >> 1);
                        const int ownView = int(own.y) * grid.columns + int(own.x);
                        cells.insert(ownView);
                        missing = missing || !held.contains(ownView);
                        glm::dvec2 slid;
                        if (slide(own.x, lower.x, a.lo.x, a.hi.x, slid.x) &&
                            slide(own.y, lower.y, a.lo.y, a.hi.y, slid.y)) {
                            const int slidView = int(slid.y) * grid.columns + int(slid.x);
                            if (!held.contains(slidView) && !missing) {
                                missing = true;
                                UNSCOPED_INFO("pose " << i << ", pixel " << px << ',' << py << ", disparity "
                                                      << d << ": slid into view " << slid.x << ',' << slid.y);
                            }
                            slidBeyondCells += cells.contains(slidView) ? 0 : 1;
                        }
                    }
                }
            }
        }
        CHECK_FALSE(missing);
        ++poses;
        fewer += int(views.size()) < grid.viewCount() ? 1 : 0;
    }
    UNSCOPED_INFO(poses << " poses, " << fewer << " with fewer than every view");
    CHECK(poses > 100);
    CHECK(fewer > poses / 4);     // not every view, every time
    CHECK(slidBeyondCells > 100); // and the slides do leave the cells the rays cross
}

} // namespace lf::test
