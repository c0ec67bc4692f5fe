#include "Scene/CaptureGrid.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lf::scene {

GridSpacing optimalGridSpacing(double horizontalFov, int width, int height, double distance, double overlap) {
    if (!(horizontalFov > 0.0 && horizontalFov < 3.14159))
        fail(Errc::InvalidArgument, "capture: horizontal field of view ", horizontalFov,
             " rad is not in (0, pi)");
    if (width <= 0 || height <= 0)
        fail(Errc::InvalidArgument, "capture: view size ", width, "x", height, " is not positive");
    if (!(distance > 0.0) || !std::isfinite(distance))
        fail(Errc::InvalidArgument, "capture: scene distance ", distance, " m is not positive");
    if (!(overlap >= 0.0) || !std::isfinite(overlap))
        fail(Errc::InvalidArgument, "capture: overlap ", overlap, " m is negative");
    const double tanH = std::tan(horizontalFov / 2.0);
    const double tanV = tanH * double(height) / double(width); // Eq. 3.9
    GridSpacing spacing;
    spacing.verticalFov = 2.0 * std::atan(tanV);
    spacing.horizontal = 2.0 * tanH * distance - overlap; // Eq. 3.16
    spacing.vertical = 2.0 * tanV * distance - overlap;   // Eq. 3.17 with o_v = o_h (3.18)
    if (spacing.horizontal <= 0.0 || spacing.vertical <= 0.0)
        fail(Errc::InvalidArgument, "capture: an overlap of ", overlap, " m at ", distance,
             " m is not smaller than the view's extent (", 2.0 * tanH * distance, " x ",
             2.0 * tanV * distance, " m): the spacing would be ", spacing.horizontal, " x ", spacing.vertical,
             " m");
    spacing.overlapStartH = distance - overlap / (2.0 * tanH); // Eq. 3.14
    spacing.overlapStartV = distance - overlap / (2.0 * tanV);
    return spacing;
}

double overlapFromFraction(double fraction, double horizontalFov, int width, int height, double distance) {
    if (!(fraction >= 0.0 && fraction < 1.0))
        fail(Errc::InvalidArgument, "capture: overlap fraction ", fraction, " is not in [0, 1)");
    const double tanH = std::tan(horizontalFov / 2.0);
    const double shortSide = 2.0 * tanH * distance * double(std::min(width, height)) / double(width);
    return fraction * shortSide;
}

double estimateSceneDistance(const ImageF& positions, const Camera& camera) {
    if (positions.channels != 4)
        fail(Errc::InvalidArgument, "capture: the position render has ", positions.channels,
             " channels, expected 4");
    glm::dvec3 sum(0.0);
    std::size_t count = 0;
    for (int y = 0; y < positions.height; ++y)
        for (int x = 0; x < positions.width; ++x) {
            const float* p = positions.pixel(x, y);
            if (p[3] > 0.0f) {
                sum += glm::dvec3(p[0], p[1], p[2]);
                ++count;
            }
        }
    if (count == 0)
        fail(Errc::InvalidArgument,
             "capture: the reference camera sees no geometry, so the scene distance cannot be estimated "
             "(give --distance)");
    const glm::dvec3 mean = sum / double(count);
    const glm::dvec3 forward = -glm::normalize(glm::dvec3(camera.cameraToWorld[2]));
    const double distance = glm::dot(mean - glm::dvec3(camera.position()), forward);
    if (!(distance > 0.0))
        fail(Errc::InvalidArgument, "capture: the average visible geometry is ", distance,
             " m along the view axis, not in front");
    return distance;
}

} // namespace lf::scene
