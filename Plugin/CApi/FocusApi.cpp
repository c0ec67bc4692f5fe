// The C ABI of the node's live focus settings (lf_focus_settings <-> lf::FocusSettings).
#include "CApi/Handles.hpp"

#include <string>

using namespace lf;
using namespace lf::capi;

namespace {

// The C values are the C++ enumerators' (same order), every one checked; the node refuses
// FocusMethod::Global itself.
#define LF_CHECK_C_ENUM(c, cpp) static_assert(int(c) == int(cpp), #c " is not " #cpp)
LF_CHECK_C_ENUM(LF_FOCUS_METHOD_PER_PIXEL, FocusMethod::PerPixel);
LF_CHECK_C_ENUM(LF_FOCUS_METHOD_FIXED, FocusMethod::Blend);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_BRUTE_FORCE, ScanMethod::BruteForce);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_EARLY_TERMINATION, ScanMethod::EarlyTermination);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_VARIABLE_STEP, ScanMethod::VariableStep);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_VARIABLE_STEP_EARLY, ScanMethod::VariableStepEarly);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_RANDOM, ScanMethod::Random);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_TOP_DOWN, ScanMethod::TopDown);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_HIERARCHICAL, ScanMethod::Hierarchical);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_GRADIENT_DESCENT, ScanMethod::GradientDescent);
LF_CHECK_C_ENUM(LF_FOCUS_SCAN_PYRAMID, ScanMethod::Pyramid);
LF_CHECK_C_ENUM(LF_FOCUS_METRIC_VARIANCE, DispersionMetric::Variance);
LF_CHECK_C_ENUM(LF_FOCUS_METRIC_TOTAL_RANGE, DispersionMetric::TotalRange);
LF_CHECK_C_ENUM(LF_FOCUS_METRIC_ELEMENT_RANGE, DispersionMetric::ElementRange);
LF_CHECK_C_ENUM(LF_FOCUS_METRIC_MEAN_ABSOLUTE_DIFFERENCE, DispersionMetric::MeanAbsoluteDifference);
LF_CHECK_C_ENUM(LF_FOCUS_DISTANCE_CHEBYSHEV_RGB, ColourDistance::ChebyshevRgb);
LF_CHECK_C_ENUM(LF_FOCUS_DISTANCE_CHEBYSHEV_YUV, ColourDistance::ChebyshevYuv);
LF_CHECK_C_ENUM(LF_FOCUS_DISTANCE_LUMA, ColourDistance::LumaOnly);
LF_CHECK_C_ENUM(LF_FOCUS_DISTANCE_WEIGHTED_YUV, ColourDistance::WeightedYuv);
LF_CHECK_C_ENUM(LF_FOCUS_EDGES_CLAMP, EdgeSampling::Clamp);
LF_CHECK_C_ENUM(LF_FOCUS_EDGES_MIRROR, EdgeSampling::Mirror);
LF_CHECK_C_ENUM(LF_FOCUS_EDGES_BLEND, EdgeSampling::Blend);
LF_CHECK_C_ENUM(LF_FOCUS_EDGES_ALTERNATE, EdgeSampling::Alternate);
LF_CHECK_C_ENUM(LF_FOCUS_RESAMPLING_BILINEAR, Resampling::Bilinear);
LF_CHECK_C_ENUM(LF_FOCUS_RESAMPLING_CUBIC, Resampling::CatmullRom);
LF_CHECK_C_ENUM(LF_FOCUS_BLOCK_SINGLE, BlockPattern::Single);
LF_CHECK_C_ENUM(LF_FOCUS_BLOCK_PINWHEEL5, BlockPattern::Pinwheel5);
LF_CHECK_C_ENUM(LF_FOCUS_FILTER_MEDIAN, MapFilter::Median);
LF_CHECK_C_ENUM(LF_FOCUS_FILTER_KUWAHARA, MapFilter::Kuwahara);
LF_CHECK_C_ENUM(LF_FOCUS_FILTER_SNN, MapFilter::SymmetricNearestNeighbour);
LF_CHECK_C_ENUM(LF_FOCUS_FILTER_WEIGHTED_MEDIAN, MapFilter::WeightedMedian);
static_assert(LF_MAX_FOCUS_FILTERS == kMaxMapFilters);

const Log kNoLog{};

template <typename E>
E enumerated(std::uint32_t value, std::uint32_t last, const char* field) {
    if (value > last)
        fail(Errc::InvalidArgument, std::string("lf_focus_settings.") + field + " is " +
                                        std::to_string(value) + " (0.." + std::to_string(last) + ")");
    return E(value);
}

bool flag(std::uint32_t value, const char* field) {
    return enumerated<std::uint32_t>(value, 1, field) != 0;
}

FocusSettings fromC(const lf_focus_settings& s) {
    FocusSettings f;
    f.method = enumerated<FocusMethod>(s.method, LF_FOCUS_METHOD_FIXED, "method");
    f.hypotheses = int(s.hypotheses);
    f.scan = enumerated<ScanMethod>(s.scan, LF_FOCUS_SCAN_PYRAMID, "scan");
    f.dispersion =
        enumerated<DispersionMetric>(s.dispersion, LF_FOCUS_METRIC_MEAN_ABSOLUTE_DIFFERENCE, "dispersion");
    f.colourDistance =
        enumerated<ColourDistance>(s.colour_distance, LF_FOCUS_DISTANCE_WEIGHTED_YUV, "colour_distance");
    f.lumaWeight = s.luma_weight;
    f.edges = enumerated<EdgeSampling>(s.edges, LF_FOCUS_EDGES_ALTERNATE, "edges");
    f.block = enumerated<BlockPattern>(s.block, LF_FOCUS_BLOCK_PINWHEEL5, "block");
    f.blockRadius = s.block_radius;
    f.saddleDetection = flag(s.saddle_detection, "saddle_detection");
    f.saddleSensitivity = s.saddle_sensitivity;
    f.borderDetection = flag(s.border_detection, "border_detection");
    f.borderCheckCount = int(s.border_check_count);
    f.borderThreshold = s.border_threshold;
    f.borderTolerance = s.border_tolerance;
    f.earlyTerminationSteps = int(s.early_termination_steps);
    f.gradientStarts = int(s.gradient_starts);
    f.pyramidRefineSteps = int(s.pyramid_refine_steps);
    f.fixedFocus = s.fixed_focus;
    f.subStep = flag(s.sub_step, "sub_step");
    f.occlusionDispersion = flag(s.occlusion_dispersion, "occlusion_dispersion");
    f.occlusionPenalty = s.occlusion_penalty;
    f.tapSigma = s.tap_sigma;
    f.guideSigma = s.guide_sigma;
    f.blendSigma = s.blend_sigma;
    f.resampling = enumerated<Resampling>(s.resampling, LF_FOCUS_RESAMPLING_CUBIC, "resampling");
    if (s.filter_count > LF_MAX_FOCUS_FILTERS)
        fail(Errc::InvalidArgument,
             "lf_focus_settings.filter_count is " + std::to_string(s.filter_count) + " (0..8)");
    f.filters.clear();
    for (std::uint32_t i = 0; i < s.filter_count; ++i)
        f.filters.push_back(
            enumerated<MapFilter>(s.filters[i], LF_FOCUS_FILTER_WEIGHTED_MEDIAN, "filters[i]"));
    return f;
}

lf_focus_settings toC(const FocusSettings& f) {
    lf_focus_settings s{};
    s.size = sizeof(lf_focus_settings);
    s.method = std::uint32_t(f.method);
    s.hypotheses = std::uint32_t(f.hypotheses);
    s.scan = std::uint32_t(f.scan);
    s.dispersion = std::uint32_t(f.dispersion);
    s.colour_distance = std::uint32_t(f.colourDistance);
    s.luma_weight = f.lumaWeight;
    s.edges = std::uint32_t(f.edges);
    s.block = std::uint32_t(f.block);
    s.block_radius = f.blockRadius;
    s.saddle_detection = f.saddleDetection ? 1u : 0u;
    s.saddle_sensitivity = f.saddleSensitivity;
    s.border_detection = f.borderDetection ? 1u : 0u;
    s.border_check_count = std::uint32_t(f.borderCheckCount);
    s.border_threshold = f.borderThreshold;
    s.border_tolerance = f.borderTolerance;
    s.early_termination_steps = std::uint32_t(f.earlyTerminationSteps);
    s.gradient_starts = std::uint32_t(f.gradientStarts);
    s.pyramid_refine_steps = std::uint32_t(f.pyramidRefineSteps);
    s.fixed_focus = f.fixedFocus;
    s.sub_step = f.subStep ? 1u : 0u;
    s.occlusion_dispersion = f.occlusionDispersion ? 1u : 0u;
    s.occlusion_penalty = f.occlusionPenalty;
    s.tap_sigma = f.tapSigma;
    s.guide_sigma = f.guideSigma;
    s.blend_sigma = f.blendSigma;
    s.resampling = std::uint32_t(f.resampling);
    s.filter_count = std::uint32_t(f.filters.size());
    for (std::size_t i = 0; i < f.filters.size(); ++i)
        s.filters[i] = std::uint32_t(f.filters[i]);
    return s;
}

} // namespace

extern "C" {

lf_result lf_node_get_focus(lf_node node, lf_focus_settings* settings) {
    const Log log = node && node->magic == kNodeMagic ? node->log : kNoLog;
    return guarded(log, "lf_node_get_focus", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(settings, "lf_focus_settings");
        *settings = toC(n.node->settings().focus);
        return LF_SUCCESS;
    });
}

lf_result lf_node_set_focus(lf_node node, const lf_focus_settings* settings) {
    const Log log = node && node->magic == kNodeMagic ? node->log : kNoLog;
    return guarded(log, "lf_node_set_focus", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(settings, "lf_focus_settings");
        node::NodeSettings next = n.node->settings();
        next.focus = fromC(*settings);
        n.node->setSettings(next); // validates every value (lf::Error naming the field)
        return LF_SUCCESS;
    });
}

} // extern "C"
