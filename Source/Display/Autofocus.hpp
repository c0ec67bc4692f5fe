#pragma once
// Choosing the zero-parallax plane of a display's views automatically, by either method of issue 14:
//   EdgeEnergy: thesis Alg. 10 on the interleaved image of a calibration (Display/EdgeEnergyFocus.hpp);
//   Ghost:      the focus-map method, the plane of least visible Eq. 4.14 ghosting (Display/GhostWidth.hpp),
//               optionally weighted to the image centre.
// Both scan the same hypotheses and report the choice, its ghost width and their time.
#include "Core/Image.hpp"
#include "Display/Calibration.hpp"
#include "Display/DisplayViews.hpp"
#include "Display/EdgeEnergyFocus.hpp"
#include "Display/GhostWidth.hpp"

#include <functional>
#include <span>
#include <string_view>

namespace lf::display {

enum class AutofocusMethod { EdgeEnergy, Ghost, GhostCentre };
const char* autofocusMethodName(AutofocusMethod method);     // "edges", "ghost", "ghost-centre"
AutofocusMethod parseAutofocusMethod(std::string_view name); // lf::Error listing the names

// The interleave the edge-energy method uses: the quilt (fixed) interleaved with per-view shifts in tile px.
// Display/Interleave.hpp's CPU reference or GpuInterleave.
using InterleaveWithShifts = std::function<ImageRGBA8(std::span<const float> tileShifts)>;

struct AutofocusContext {
    const DisplayViewSet* views = nullptr; // the rendered views and the centre's focus map
    QuiltLayout layout;
    TileFit fit = TileFit::Letterbox;
    GridMetadata grid;
    InterleaveWithShifts interleave; // of the quilt at zero parallax 0; only for EdgeEnergy
    DifferenceOfGaussians dog;
};

struct AutofocusResult {
    FocusChoice choice;
    GhostStatistics ghost;     // at the chosen plane, over the centre's focus map
    double milliseconds = 0.0; // wall clock of the method (the views' rendering excluded)
};

AutofocusResult autofocus(AutofocusMethod method, const AutofocusContext& context,
                          const std::vector<float>& hypotheses);

} // namespace lf::display
