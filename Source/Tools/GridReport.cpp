#include "Tools/GridReport.hpp"

#include "Tools/CommonOptions.hpp"

#include <cstdio>
#include <numbers>

namespace lf::tools {

void printCameraMetadata(const GridMetadata& g) {
    std::printf("view size    %d x %d px\n", g.width, g.height);
    std::printf("spacing      %g x %g m (row ratio %g)\n", g.spacingX, g.spacingY, g.rowRatio());
    if (g.fovX > 0.0) {
        std::printf("fov x        %g deg (fx %g px)\n", g.fovX * 180.0 / std::numbers::pi, g.focalLengthX());
    } else {
        std::printf("fov x        unknown\n");
    }
    std::printf("d0           %g px\n", g.d0);
    if (g.focusRange) {
        std::printf("focus range  %s .. %s px per column step\n", formatNumber(g.focusRange->min).c_str(),
                    formatNumber(g.focusRange->max).c_str());
    } else {
        std::printf("focus range  none (renderers estimate it, Alg. 4)\n");
    }
}

} // namespace lf::tools
