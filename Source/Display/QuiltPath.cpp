#include "Display/QuiltPath.hpp"

#include "Core/Error.hpp"

namespace lf::display {
namespace {

float along(const std::pair<float, float>& ends, int frame, int frames) {
    const float t = frames > 1 ? float(frame) / float(frames - 1) : 0.0f;
    return ends.first + (ends.second - ends.first) * t;
}

} // namespace

void validate(const QuiltPath& path, const GridMetadata& grid) {
    if (path.frames < 1 || path.frames > kMaxPathFrames)
        fail(Errc::InvalidArgument, "a quilt path of ", path.frames, " frames is not in 1..", kMaxPathFrames);
    if (path.rows)
        for (const float row : {path.rows->first, path.rows->second})
            if (!(row >= 0.0f && row <= float(grid.rows - 1)))
                fail(Errc::InvalidArgument, "path row ", row, " is outside the grid's rows 0..",
                     grid.rows - 1);
}

QuiltRequest frameRequest(const QuiltRequest& base, const QuiltPath& path, int frame,
                          std::optional<float> chosenPlane) {
    QuiltRequest request = base;
    if (path.rows)
        request.cameras.row = along(*path.rows, frame, path.frames);
    if (path.focus)
        request.zeroParallax = along(*path.focus, frame, path.frames);
    else if (frame > 0 && chosenPlane)
        request.zeroParallax = chosenPlane;
    return request;
}

} // namespace lf::display
