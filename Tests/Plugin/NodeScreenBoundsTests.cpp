// Cost follows coverage (issue 11 item 2): the screen rectangle the node's passes run over is tight for any
// pose — a proxy partly behind the camera, a rotated camera, a camera inside the box — and empty when no
// pixel's ray meets the proxy (behind the camera, off-screen, a window seen from behind). Checked on the CPU
// against the rays' analytic coverage, pixel by pixel, over a few hundred poses.
#include "Node/CameraMath.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace lf::test {
namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 64;

// Whether the ray through pixel (x, y) meets the proxy from a camera looking into the scene (the shaders'
// coverageOf: rays that head towards −z only; the window from its front; the box's slab).
bool covers(const node::ProxyShape& proxy, const glm::dmat4& clipToAsset, const glm::dvec3& camera, double x,
            double y) {
    const glm::dvec2 ndc(x / kWidth * 2.0 - 1.0, y / kHeight * 2.0 - 1.0);
    const glm::dvec4 q = clipToAsset * glm::dvec4(ndc, 0.5, 1.0);
    const glm::dvec3 direction = (glm::dvec3(q) - camera * q.w) * (q.w < 0.0 ? -1.0 : 1.0);
    if (direction.z >= -1e-12)
        return false;
    const glm::dvec3 half(proxy.halfWidth, proxy.halfHeight, 0.5 * proxy.depth);
    if (!proxy.box) {
        if (camera.z < 0.0)
            return false;
        const glm::dvec3 hit = camera + direction * (-camera.z / direction.z);
        return std::abs(hit.x) <= half.x && std::abs(hit.y) <= half.y;
    }
    const glm::dvec3 centre(0.0, 0.0, -0.5 * proxy.depth);
    const glm::dvec3 t0 = (centre - half - camera) / direction, t1 = (centre + half - camera) / direction;
    const glm::dvec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
    const double tMin = std::max({lo.x, lo.y, lo.z, 0.0}), tMax = std::min({hi.x, hi.y, hi.z});
    return tMax > tMin;
}

} // namespace

TEST_CASE("The proxy's screen rectangle holds every covered pixel, tightly, for any pose", "[node]") {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const node::ScreenRect viewport{0, 0, kWidth, kHeight};
    int poses = 0, empty = 0, partlyBehind = 0, inside = 0, loose = 0;
    for (int i = 0; i < 400; ++i) {
        const bool box = i % 2 == 1;
        const node::ProxyShape proxy{0.3f, 0.2f, box, box ? 0.5f : 0.0f};
        // Cameras around and inside the proxy, looking anywhere (rolled too).
        // Every tenth camera on the window's plane, as a capture camera is.
        const glm::vec3 eye(0.6f * unit(random), 0.5f * unit(random),
                            i % 10 == 0 ? 0.0f : 0.2f + 0.6f * unit(random));
        const glm::vec3 forward = glm::normalize(glm::vec3(unit(random), unit(random), unit(random) - 0.6f));
        const glm::vec3 up = glm::normalize(glm::vec3(unit(random), 1.0f, unit(random)));
        if (std::abs(glm::dot(forward, up)) > 0.95f)
            continue;
        const glm::mat4 view = glm::lookAt(eye, eye + forward, up);
        const glm::mat4 projection =
            node::perspective(1.2f, float(kWidth) / kHeight, 0.01f, 50.0f,
                              i % 4 < 2 ? node::DepthConvention::Standard : node::DepthConvention::Reverse);
        const glm::mat4 assetToClip = projection * view;
        const node::ScreenRect rect = node::proxyScreenRect(proxy, assetToClip, eye, viewport);
        const glm::dmat4 clipToAsset = glm::inverse(glm::dmat4(assetToClip));
        int x0 = kWidth, y0 = kHeight, x1 = -1, y1 = -1, outside = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                if (!covers(proxy, clipToAsset, glm::dvec3(eye), x + 0.5, y + 0.5))
                    continue;
                x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
                outside +=
                    x >= rect.x && x < rect.x + rect.width && y >= rect.y && y < rect.y + rect.height ? 0 : 1;
            }
        }
        INFO("pose " << i << (box ? " box" : " window") << ", rect " << rect.x << ',' << rect.y << ' '
                     << rect.width << 'x' << rect.height);
        CHECK(outside == 0); // every covered pixel lies inside the rectangle
        if (eye.z == 0.0f && !box)
            continue; // on the window's plane its bounds are the viewport's or a line: containment is the
                      // test
        ++poses;
        if (x1 < 0) {
            empty += rect.empty() ? 1 : 0;
            loose += rect.empty() ? 0 : 1;
            continue;
        }
        // Tight: within the covered pixels' bounds plus, per side, a pixel of rounding outwards and a pixel
        // between an edge and the centres (no slack: the map's reads clamp to its edge).
        const bool tight = rect.x >= x0 - 2 && rect.y >= y0 - 2 && rect.x + rect.width <= x1 + 3 &&
                           rect.y + rect.height <= y1 + 3;
        loose += tight ? 0 : 1;
        // Even then, never much more than the covered pixels' bounds (never the whole viewport for a corner).
        const int boundsArea = std::min(x1 - x0 + 7, kWidth) * std::min(y1 - y0 + 7, kHeight);
        CHECK(rect.width * rect.height <= boundsArea * 3 / 2);
        for (float z : {0.0f, -proxy.depth}) {
            for (float sx : {-1.0f, 1.0f}) {
                for (float sy : {-1.0f, 1.0f}) {
                    const glm::vec4 corner =
                        view * glm::vec4(sx * proxy.halfWidth, sy * proxy.halfHeight, z, 1.0f);
                    if (corner.z > 0.0f) {
                        ++partlyBehind;
                        goto counted;
                    }
                }
            }
        }
    counted:
        inside += box && std::abs(eye.x) < proxy.halfWidth && std::abs(eye.y) < proxy.halfHeight &&
                          eye.z < 0.0f && eye.z > -proxy.depth
                      ? 1
                      : 0;
    }
    // Bounds a few pixels larger than that (a silhouette that only grazes a corner, an edge nearly along a
    // ray) are allowed on a few poses; an empty region must give an empty rectangle (no pass at all).
    // (A pixel of slack around the rectangle makes 26 of the 349 poses loose.)
    INFO("loose rectangles: " << loose << " of " << poses);
    CHECK(loose <= poses / 25);
    CHECK(empty > 20);
    CHECK(partlyBehind > 20);
    CHECK(inside > 3);
}

} // namespace lf::test
