#include "Scene/CaptureVisibility.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Scene/JsonFile.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::scene {
namespace {

using nlohmann::json;

constexpr double kDepthTolerance = 0.01; // relative: depth maps are box-filtered means of the samples

const json& member(const json& root, const char* name) {
    if (!root.contains(name))
        fail(Errc::BadAsset, name, ": required field is missing");
    return root[name];
}

double finite(const json& value, const std::string& field) {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
        fail(Errc::BadAsset, field, ": expected a finite number, got ", value.dump());
    return value.get<double>();
}

// Two positive numbers, [a, b].
std::pair<double, double> positivePair(const json& root, const char* name) {
    const json& value = member(root, name);
    if (!value.is_array() || value.size() != 2)
        fail(Errc::BadAsset, name, ": expected two numbers, got ", value.dump());
    const double a = finite(value[0], std::string(name) + "[0]");
    const double b = finite(value[1], std::string(name) + "[1]");
    if (!(a > 0.0) || !(b > 0.0))
        fail(Errc::BadAsset, name, ": expected two positive numbers, got ", value.dump());
    return {a, b};
}

// The depths a view's samples saw over the 3 x 3 texels around the one `pixel` falls in (the capture's span
// maps: each texel's nearest and farthest sample), background as infinity; false when the pixel lies outside
// the image. The neighbours are included because a point between a texel's samples has a depth between
// theirs and its neighbours' (a surface at a grazing angle, an edge).
bool footprint(const ImageF& span, const glm::dvec2& pixel, double& nearest, double& farthest) {
    if (!(pixel.x >= 0.0 && pixel.y >= 0.0 && pixel.x <= span.width && pixel.y <= span.height))
        return false;
    const int cx = std::min(int(pixel.x), span.width - 1), cy = std::min(int(pixel.y), span.height - 1);
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    nearest = kInfinity;
    farthest = 0.0;
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, span.height - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, span.width - 1); ++x) {
            const float* texel = span.pixel(x, y);
            const bool anyGeometry = texel[2] > 0.0f, allGeometry = texel[2] >= 1.0f;
            nearest = std::min(nearest, anyGeometry ? double(texel[0]) : kInfinity);
            farthest = std::max(farthest, allGeometry ? double(texel[1]) : kInfinity);
        }
    return true;
}

} // namespace

CaptureVisibility::CaptureVisibility(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / "capture.json";
    const json root = readJsonObject(file, "(the output of `lightfield capture`)");
    try {
        const auto [columns, rows] = positivePair(root, "grid");
        const auto [width, height] = positivePair(root, "size");
        if (columns != std::floor(columns) || rows != std::floor(rows) || columns < 2 || rows < 2 ||
            columns > 64 || rows > 64)
            fail(Errc::BadAsset, "grid: expected whole numbers of columns and rows in 2..64, got ",
                 root["grid"].dump());
        if (width != std::floor(width) || height != std::floor(height) || width > 16384 || height > 16384)
            fail(Errc::BadAsset, "size: expected whole numbers of pixels up to 16384, got ",
                 root["size"].dump());
        const auto [spacingX, spacingY] = positivePair(root, "spacing");
        const double fovX = finite(member(root, "fov_x_degrees"), "fov_x_degrees");
        const double fovY = finite(member(root, "fov_y_degrees"), "fov_y_degrees");
        if (!(fovX > 0.0 && fovX < 179.0) || !(fovY > 0.0 && fovY < 179.0))
            fail(Errc::BadAsset, "fov_x_degrees, fov_y_degrees: expected angles in (0, 179), got ", fovX,
                 ", ", fovY);
        if (root.contains("depth_warp"))
            fail(Errc::BadAsset,
                 "depth_warp: the capture was depth-warped (thesis Eq. 4.17-4.19), so its views are not of "
                 "the "
                 "scene as it is and the scene is no ground truth for them");
        if (finite(member(root, "d0"), "d0") != 0.0)
            fail(Errc::BadAsset, "d0: the capture's views are parallel and unshifted (d0 = 0), got ",
                 root["d0"].dump());
        distance_ = finite(member(root, "distance"), "distance");
        if (!(distance_ > 0.0))
            fail(Errc::BadAsset, "distance: expected a positive number, got ", root["distance"].dump());
        // Checked as a sign of a sound file, not kept: the truth's samples are the evaluation's own
        // (InSceneTruth::kDefaultSupersample), not the capture's.
        const double supersample = finite(member(root, "supersample"), "supersample");
        if (supersample != std::floor(supersample) || supersample < 1 || supersample > 8)
            fail(Errc::BadAsset, "supersample: expected a whole number in 1..8, got ",
                 root["supersample"].dump());
        animation_ = int(finite(member(root, "animation"), "animation"));
        time_ = float(finite(member(root, "time"), "time"));
        const json& matrix = member(root, "asset_to_world");
        if (!matrix.is_array() || matrix.size() != 16)
            fail(Errc::BadAsset, "asset_to_world: expected 16 numbers, got ", matrix.dump());
        for (int i = 0; i < 16; ++i)
            assetToWorld_[i / 4][i % 4] =
                float(finite(matrix[std::size_t(i)], "asset_to_world[" + std::to_string(i) + "]"));

        grid_.columns = int(columns);
        grid_.rows = int(rows);
        grid_.width = int(width);
        grid_.height = int(height);
        grid_.spacingX = spacingX;
        grid_.spacingY = spacingY;
        grid_.fovX = glm::radians(fovX);
        fx_ = width / (2.0 * std::tan(grid_.fovX / 2.0));
        fy_ = height / (2.0 * std::tan(glm::radians(fovY) / 2.0));
    } catch (const Error& error) {
        fail(error.category(), file.string(), ": ", error.what());
    }
    for (int r = 0; r < grid_.rows; ++r)
        for (int c = 0; c < grid_.columns; ++c) {
            const std::filesystem::path map =
                folder / "depth" / (std::to_string(r) + "_" + std::to_string(c) + "_span.pfm");
            std::error_code error;
            if (!std::filesystem::exists(map, error))
                fail(Errc::BadAsset, map.string(),
                     ": missing (the depth spans of every view; captures made before they were "
                     "written need `lightfield capture` again)");
            ImageF span = readPfm(map);
            if (span.width != grid_.width || span.height != grid_.height || span.channels != 3)
                fail(Errc::BadAsset, map.string(), ": ", span.width, "x", span.height, "x", span.channels,
                     ", expected ", grid_.width, "x", grid_.height, "x3 (the view size of ", file.string(),
                     ")");
            spans_.push_back(std::move(span));
        }
}

bool CaptureVisibility::project(const glm::dvec3& point, int column, int row, glm::dvec2& pixel) const {
    if (!(point.z < 0.0))
        return false;
    const double x = point.x - (column - (grid_.columns - 1) / 2.0) * grid_.spacingX;
    const double y = point.y + (row - (grid_.rows - 1) / 2.0) * grid_.spacingY;
    pixel = {grid_.width / 2.0 + fx_ * x / -point.z, grid_.height / 2.0 - fy_ * y / -point.z};
    return true;
}

template <typename Test>
bool CaptureVisibility::anyView(const glm::dvec3& point, Test test) const {
    for (int r = 0; r < grid_.rows; ++r)
        for (int c = 0; c < grid_.columns; ++c) {
            glm::dvec2 pixel;
            double nearest = 0.0, farthest = 0.0;
            if (project(point, c, r, pixel) && footprint(span(c, r), pixel, nearest, farthest) &&
                test(nearest, farthest))
                return true;
        }
    return false;
}

bool CaptureVisibility::surfaceSeen(const glm::dvec3& point) const {
    const double z = -point.z;
    return anyView(point, [z](double nearest, double farthest) {
        return z >= nearest * (1.0 - kDepthTolerance) && z <= farthest * (1.0 + kDepthTolerance);
    });
}

bool CaptureVisibility::seenPast(const glm::dvec3& point) const {
    const double z = -point.z;
    return anyView(point, [z](double nearest, double) { return nearest >= z * (1.0 - kDepthTolerance); });
}

bool CaptureVisibility::backgroundSeen(const glm::dvec3& direction) const {
    if (!(direction.z < 0.0))
        return false;
    // Parallel views see a direction at the same pixel; any view that saw no geometry there saw the
    // background.
    const glm::dvec3 far = direction / -direction.z;
    const glm::dvec2 pixel{grid_.width / 2.0 + fx_ * far.x, grid_.height / 2.0 - fy_ * far.y};
    for (const ImageF& map : spans_) {
        double nearest = 0.0, farthest = 0.0;
        if (footprint(map, pixel, nearest, farthest) && std::isinf(farthest))
            return true;
    }
    return false;
}

} // namespace lf::scene
