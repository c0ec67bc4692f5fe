#include "Display/Autofocus.hpp"

#include "Core/Error.hpp"

#include <chrono>

namespace lf::display {

const char* autofocusMethodName(AutofocusMethod method) {
    switch (method) {
    case AutofocusMethod::EdgeEnergy:
        return "edges";
    case AutofocusMethod::Ghost:
        return "ghost";
    case AutofocusMethod::GhostCentre:
        return "ghost-centre";
    }
    return "?";
}

AutofocusMethod parseAutofocusMethod(std::string_view name) {
    for (AutofocusMethod method :
         {AutofocusMethod::EdgeEnergy, AutofocusMethod::Ghost, AutofocusMethod::GhostCentre})
        if (name == autofocusMethodName(method))
            return method;
    fail(Errc::InvalidArgument, "unknown autofocus method '", name,
         "' (methods: edges, ghost, ghost-centre)");
}

AutofocusResult autofocus(AutofocusMethod method, const AutofocusContext& context,
                          const std::vector<float>& hypotheses) {
    if (!context.views)
        fail(Errc::InvalidArgument, "autofocus without rendered views");
    const DisplayViewSet& set = *context.views;
    const float ghostScale = ghostPixelsPerDisparity(set.views, context.layout, context.grid, context.fit);
    const auto start = std::chrono::steady_clock::now();
    AutofocusResult result;
    if (method == AutofocusMethod::EdgeEnergy) {
        if (!context.interleave)
            fail(Errc::InvalidArgument, "the edge-energy autofocus needs an interleave (a calibration)");
        const float tileScale =
            tilePixelsPerViewPixel(context.layout, context.grid.width, context.grid.height, context.fit);
        result.choice = edgeEnergyFocus(
            hypotheses,
            [&](float focus) {
                std::vector<float> shifts = zeroParallaxShifts(set.views, focus);
                for (float& shift : shifts)
                    shift *= tileScale;
                return context.interleave(shifts);
            },
            context.dog);
    } else {
        GhostFocusOptions options;
        options.centreWeighted = method == AutofocusMethod::GhostCentre;
        result.choice = ghostFocus(set.centreFocusMap, hypotheses, ghostScale, options);
    }
    result.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.ghost = ghostStatistics(set.centreFocusMap, result.choice.focus, ghostScale);
    return result;
}

} // namespace lf::display
