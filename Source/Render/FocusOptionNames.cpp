#include "Render/FocusOptionNames.hpp"

#include <array>

namespace lf {

namespace {
using namespace std::string_view_literals;

constexpr std::array scanNames{
    std::pair{ScanMethod::BruteForce, "brute"sv},
    std::pair{ScanMethod::EarlyTermination, "early"sv},
    std::pair{ScanMethod::VariableStep, "variable"sv},
    std::pair{ScanMethod::VariableStepEarly, "variable-early"sv},
    std::pair{ScanMethod::Random, "random"sv},
    std::pair{ScanMethod::TopDown, "top-down"sv},
    std::pair{ScanMethod::Hierarchical, "hierarchical"sv},
    std::pair{ScanMethod::GradientDescent, "gradient"sv},
    std::pair{ScanMethod::Pyramid, "pyramid"sv},
};
constexpr std::array dispersionNames{
    std::pair{DispersionMetric::Variance, "variance"sv},
    std::pair{DispersionMetric::TotalRange, "range"sv},
    std::pair{DispersionMetric::ElementRange, "erange"sv},
    std::pair{DispersionMetric::MeanAbsoluteDifference, "mad"sv},
};
constexpr std::array colourNames{
    std::pair{ColourDistance::ChebyshevRgb, "rgb"sv},
    std::pair{ColourDistance::ChebyshevYuv, "yuv"sv},
    std::pair{ColourDistance::LumaOnly, "y"sv},
    std::pair{ColourDistance::WeightedYuv, "wyuv"sv},
};
constexpr std::array edgeNames{
    std::pair{EdgeSampling::Clamp, "clamp"sv},
    std::pair{EdgeSampling::Mirror, "mirror"sv},
    std::pair{EdgeSampling::Blend, "blend"sv},
    std::pair{EdgeSampling::Alternate, "alternate"sv},
};
constexpr std::array resamplingNames{
    std::pair{Resampling::Bilinear, "bilinear"sv},
    std::pair{Resampling::CatmullRom, "cubic"sv},
};
constexpr std::array filterNames{
    std::pair{MapFilter::Median, "median"sv},
    std::pair{MapFilter::Kuwahara, "kuwahara"sv},
    std::pair{MapFilter::SymmetricNearestNeighbour, "snn"sv},
    std::pair{MapFilter::WeightedMedian, "wmedian"sv},
};
constexpr std::array methodNames{
    std::pair{FocusMethod::PerPixel, "perpixel"sv},
    std::pair{FocusMethod::Blend, "blend"sv},
    std::pair{FocusMethod::Global, "global"sv},
};
constexpr std::array blockNames{
    std::pair{BlockPattern::Single, "single"sv},
    std::pair{BlockPattern::Pinwheel5, "pinwheel"sv},
};
} // namespace

template <>
OptionNameTable<ScanMethod> names<ScanMethod>() {
    return scanNames;
}
template <>
OptionNameTable<DispersionMetric> names<DispersionMetric>() {
    return dispersionNames;
}
template <>
OptionNameTable<ColourDistance> names<ColourDistance>() {
    return colourNames;
}
template <>
OptionNameTable<EdgeSampling> names<EdgeSampling>() {
    return edgeNames;
}
template <>
OptionNameTable<Resampling> names<Resampling>() {
    return resamplingNames;
}
template <>
OptionNameTable<MapFilter> names<MapFilter>() {
    return filterNames;
}
template <>
OptionNameTable<FocusMethod> names<FocusMethod>() {
    return methodNames;
}
template <>
OptionNameTable<BlockPattern> names<BlockPattern>() {
    return blockNames;
}

} // namespace lf
