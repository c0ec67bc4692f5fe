#include "Node/ViewSelection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <span>

namespace lf::node {

namespace {

std::vector<int> allViews(const GridMetadata& grid) {
    std::vector<int> views(std::size_t(grid.viewCount()));
    for (int i = 0; i < grid.viewCount(); ++i)
        views[std::size_t(i)] = i;
    return views;
}

// A closed half-space n·p <= c over p = (x, y, depth) (depth: m in front of the plane, = −asset z).
struct HalfSpace {
    glm::dvec3 n;
    double c;
};

// The vertices of the bounded polytope ∩ spaces (each the meeting point of three planes that keeps to the
// others): a linear-fractional function whose denominator keeps its sign over it takes its extremes there.
std::vector<glm::dvec3> polytopeVertices(std::span<const HalfSpace> spaces) {
    std::vector<glm::dvec3> vertices;
    const std::size_t n = spaces.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            for (std::size_t k = j + 1; k < n; ++k) {
                const glm::dmat3 m = glm::transpose(glm::dmat3(spaces[i].n, spaces[j].n, spaces[k].n));
                const double det = glm::determinant(m);
                if (std::abs(det) <
                    1e-12 * glm::length(spaces[i].n) * glm::length(spaces[j].n) * glm::length(spaces[k].n))
                    continue;
                const glm::dvec3 p = glm::inverse(m) * glm::dvec3(spaces[i].c, spaces[j].c, spaces[k].c);
                const bool inside = std::all_of(spaces.begin(), spaces.end(), [&](const HalfSpace& s) {
                    return glm::dot(s.n, p) <=
                           s.c + 1e-9 * (glm::length(s.n) * (1.0 + glm::length(p)) + std::abs(s.c));
                });
                if (inside)
                    vertices.push_back(p);
            }
    return vertices;
}

// One grid axis of the captured aperture (node_ray.glsl apertureOf): view index i (continuous) sees the point
// p at its pixel u_i = A(p) − d(p)·ratio·(i − centre), so the views that see p fully (`band` px inside) run
// from a(p) to b(p), each e(β) = centre + N(β, p) / D(p) with N = (β − A)·z and D = −ratio·d·z affine in p.
struct ApertureAxis {
    double size;    // view px along the axis
    double centre;  // index of the grid's centre
    int count;      // views along the axis
    double ratio;   // the axis' disparity ratio (1 for columns, the row ratio for rows)
    double focal;   // px
    double sign;    // +1: A = size/2 + f·x/z (columns), −1: A = size/2 − f·y/z (rows)
    int coordinate; // 0: x, 1: y

    // N(β, p) as n·p (affine part folded in: N is linear in p because A·z is).
    glm::dvec3 numerator(double beta) const {
        glm::dvec3 n(0.0);
        n[coordinate] = -sign * focal;
        n.z = beta - 0.5 * size;
        return n;
    }
};

// D(p) = −ratio·(sx·f − d0·z) as n·p + c.
struct Denominator {
    glm::dvec3 n;
    double c;
    double at(const glm::dvec3& p) const { return glm::dot(n, p) + c; }
};

} // namespace

std::vector<int> viewsForRect(const GridMetadata& grid, const glm::mat4& clipToAsset,
                              const glm::vec3& cameraAsset, const ScreenRect& rect,
                              const ScreenRect& viewport, const RayReach& reach) {
    const float m = reach.marginPixels;
    const float xs[2] = {float(rect.x) - m, float(rect.x + rect.width) + m};
    const float ys[2] = {float(rect.y) - m, float(rect.y + rect.height) + m};
    float c0 = INFINITY, r0 = INFINITY, c1 = -INFINITY, r1 = -INFINITY;
    std::array<glm::dvec3, 4> directions{}; // (x, y, depth) per corner, around the rectangle
    int entering = 0;
    for (int corner = 0; corner < 4; ++corner) {
        const float px = xs[(corner == 1 || corner == 2) ? 1 : 0];
        const float py = ys[corner >= 2 ? 1 : 0];
        const glm::vec2 ndc((px - float(viewport.x)) / float(viewport.width) * 2.0f - 1.0f,
                            (py - float(viewport.y)) / float(viewport.height) * 2.0f - 1.0f);
        const glm::vec4 q = clipToAsset * glm::vec4(ndc, 0.5f, 1.0f);
        const glm::vec3 direction = (glm::vec3(q) - cameraAsset * q.w) * (q.w < 0.0f ? -1.0f : 1.0f);
        if (direction.z >= -1e-12f)
            continue;
        directions[std::size_t(entering++)] = glm::dvec3(direction.x, direction.y, -direction.z);
        const glm::vec3 hit = cameraAsset + direction * (-cameraAsset.z / direction.z);
        const float column = float(hit.x / grid.spacingX + 0.5 * (grid.columns - 1));
        const float row = float(-hit.y / grid.spacingY + 0.5 * (grid.rows - 1));
        c0 = std::min(c0, column);
        c1 = std::max(c1, column);
        r0 = std::min(r0, row);
        r1 = std::max(r1, row);
    }
    if (entering == 0)
        return {}; // no ray of the rectangle enters the scene side of the plane
    if (entering < 4)
        return allViews(grid);
    const auto lowerCell = [](float position, int count) {
        const float clamped = std::clamp(position, 0.0f, float(count - 1));
        return std::min(int(std::floor(clamped)), count - 2);
    };
    int lo[2] = {lowerCell(c0, grid.columns), lowerCell(r0, grid.rows)};
    int hi[2] = {lowerCell(c1, grid.columns) + 1, lowerCell(r1, grid.rows) + 1};

    // Where a cell's views do not see a ray's point, the shaders slide the cell into the views that do
    // (node_ray.glsl seeingCorner): its lower index becomes clamp(lower, L, H − 1) for the seeing span
    // [L, H], or both corners L = H. So the slid views lie in [min(lower, H − 1), max(lower, L) + 1]: the
    // least H and the greatest L over the points the rays can reach bound them. Those points fill the
    // rectangle's frustum between the reach's depths, cut where the disparity changes sign (the aperture's
    // ends are linear-fractional in p there and take their extremes at vertices), and only points some view
    // sees (b ≥ 0, a ≤ count − 1) can slide.
    const glm::dvec3 camera(cameraAsset.x, cameraAsset.y, -cameraAsset.z);
    const double f = grid.focalLengthX();
    const double sx = grid.spacingX;
    const ApertureAxis axes[2] = {
        {double(grid.width), 0.5 * (grid.columns - 1), grid.columns, 1.0, f, 1.0, 0},
        {double(grid.height), 0.5 * (grid.rows - 1), grid.rows, grid.rowRatio(), f, -1.0, 1}};
    std::vector<HalfSpace> frustum;
    for (int i = 0; i < 4; ++i) {
        glm::dvec3 n = glm::cross(directions[std::size_t(i)], directions[std::size_t((i + 1) % 4)]);
        if (glm::dot(n, directions[std::size_t((i + 2) % 4)]) < 0.0)
            n = -n; // n·(p − camera) >= 0 inside
        frustum.push_back({-n, -glm::dot(n, camera)});
    }
    frustum.push_back({{0.0, 0.0, -1.0}, -std::max(reach.nearDepth, camera.z)});
    frustum.push_back({{0.0, 0.0, 1.0}, reach.farDepth});
    const double zeroDisparityDepth = grid.d0 > 0.0 ? sx * f / grid.d0 : INFINITY;
    double leastHigh[2] = {INFINITY, INFINITY}, greatestLow[2] = {-INFINITY, -INFINITY};
    for (const double sign : {-1.0, 1.0}) { // D < 0 (disparity > 0, nearer than zero disparity), D > 0
        std::vector<HalfSpace> spaces = frustum;
        if (std::isfinite(zeroDisparityDepth))
            spaces.push_back(sign < 0.0 ? HalfSpace{{0.0, 0.0, 1.0}, zeroDisparityDepth * (1.0 - 1e-6)}
                                        : HalfSpace{{0.0, 0.0, -1.0}, -zeroDisparityDepth * (1.0 + 1e-6)});
        else if (sign > 0.0)
            continue;
        Denominator denominators[2];
        glm::dvec3 highN[2], lowN[2];
        for (int k = 0; k < 2; ++k) {
            const ApertureAxis& a = axes[k];
            denominators[k] = {{0.0, 0.0, a.ratio * grid.d0}, -a.ratio * sx * f};
            // e is monotonic in β with the sign of D: the high end is at β = band for D < 0.
            highN[k] = a.numerator(sign < 0.0 ? reach.band : a.size - reach.band);
            lowN[k] = a.numerator(sign < 0.0 ? a.size - reach.band : reach.band);
            const Denominator& d = denominators[k];
            // sign·(N_high + centre·D) >= 0 and sign·(N_low + (centre − (count − 1))·D) <= 0.
            spaces.push_back({-sign * (highN[k] + a.centre * d.n), sign * a.centre * d.c});
            spaces.push_back({sign * (lowN[k] + (a.centre - (a.count - 1)) * d.n),
                              -sign * (a.centre - (a.count - 1)) * d.c});
        }
        for (const glm::dvec3& p : polytopeVertices(spaces))
            for (int k = 0; k < 2; ++k) {
                const double d = denominators[k].at(p);
                leastHigh[k] = std::min(leastHigh[k], axes[k].centre + glm::dot(highN[k], p) / d);
                greatestLow[k] = std::max(greatestLow[k], axes[k].centre + glm::dot(lowN[k], p) / d);
            }
    }
    for (int k = 0; k < 2; ++k) {
        const int count = axes[k].count;
        if (std::isfinite(leastHigh[k]))
            lo[k] =
                std::min(lo[k], int(std::floor(std::clamp(leastHigh[k], 0.0, double(count - 1)) + 1e-4)) - 1);
        if (std::isfinite(greatestLow[k]))
            hi[k] = std::max(hi[k],
                             int(std::ceil(std::clamp(greatestLow[k], 0.0, double(count - 1)) - 1e-4)) + 1);
        lo[k] = std::max(lo[k], 0);
        hi[k] = std::min(hi[k], count - 1);
    }
    std::vector<int> views;
    for (int r = lo[1]; r <= hi[1]; ++r)
        for (int c = lo[0]; c <= hi[0]; ++c)
            views.push_back(r * grid.columns + c);
    return views;
}
glm::mat4 extrapolateView(const glm::mat4& previous, const glm::mat4& current) {
    return current * glm::inverse(previous) * current;
}

std::vector<int> viewsNotIn(const std::vector<int>& next, const std::vector<int>& current) {
    std::vector<int> result;
    std::set_difference(next.begin(), next.end(), current.begin(), current.end(), std::back_inserter(result));
    return result;
}

} // namespace lf::node
