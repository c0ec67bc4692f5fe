// Structs and constants shared by the GLSL passes and the C++ that feeds them. Include from GLSL
// (after #version) or from C++; sizes are checked with static_assert on the C++ side, enum values against
// the C++ enums by Render/ShaderEnumChecks.hpp.
//
// The maths of the focus scan is written once, in the subset of GLSL that C++ also compiles (GLM gives C++
// GLSL's types and built-ins): the *.h headers beside this one. Their rules: explicit conversions
// (float(k)), float literals with an f suffix, no swizzles (vec3(v), v.x), no array constructors, no
// texture or image built-ins (the includer samples), LF_INOUT(T) for inout parameters, and LF_INLINE before
// each function of a header that is not hosted. A "hosted" header (dispersion.h, scan_cost.h, scans.h)
// keeps per-invocation globals or calls functions its includer defines; C++ includes it inside a class
// body, one instance per thread, so the globals are members and the callbacks member functions
// (Render/ScanKernel.hpp). A hosted header includes nothing itself and has no include guard.
//
// Control values: a value that decides a branch or a loop bound (counts, flags, modes) is read from a
// storage buffer, never from a uniform buffer or push constants. lavapipe (Mesa 22.3) inlines uniform and
// push-constant values that feed such conditions into the shader and compiles it again at every bind
// (its uniform inlining, lvp_execute.c); focus_scan.comp's loops paid 1.3-2.3 s of compilation per render
// that way (docs/benchmarks.md, "the lavapipe recompile trap"). Push constants stay for values that only
// enter arithmetic or a test against the invocation's own id (the map size of a bounds check). Measured
// exceptions: view_prepare.comp's and yuv_to_rgb.comp's flags compile once per pipeline whatever their
// values (lavapipe stops inlining a shader whose first inlining removes too little of it;
// Tests/Codec/RecompileProbe.cpp measures it); a new flag in them that guards a loop needs measuring again.
#ifndef LF_SHARED_H
#define LF_SHARED_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::shader {
using uint = std::uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec2 = glm::ivec2;
using ivec4 = glm::ivec4;
// The GLSL built-ins the shared headers use.
using glm::abs;
using glm::all;
using glm::clamp;
using glm::dot;
using glm::floor;
using glm::greaterThanEqual;
using glm::lessThanEqual;
using glm::max;
using glm::min;
using glm::mix;
using std::exp;
#define LF_INOUT(T) T&
// A function of a shared header that is not hosted is defined in every C++ unit that includes it.
#define LF_INLINE inline
#define LF_STATIC_ASSERT_SIZE(type, size)                                                                    \
    static_assert(sizeof(type) == (size), #type " layout drifted from GLSL");
#else
#define LF_INOUT(T) inout T
#define LF_INLINE
#define LF_STATIC_ASSERT_SIZE(type, size)
#endif

#define LF_MAX_VIEWS 16
#define LF_SCAN_GROUP 8
#define LF_BLOCK_SIZE 16

// Flags of ScanConstants::flags.
#define LF_FLAG_SADDLE 1u
#define LF_FLAG_BORDER 2u
#define LF_FLAG_SUB_STEP 4u // sub-step refinement of the chosen hypothesis (parabola through its neighbours)
#define LF_FLAG_GUIDE 8u    // also write the consensus colour at the chosen focus (the guided filters' guide)

// Specialisation constants of focus_scan.comp (ids) and their values: the variant switches, folded away by
// the driver. Never loop trip counts (see FocusScanPush).
#define LF_SPEC_SCAN 0
#define LF_SPEC_METRIC 1
#define LF_SPEC_EDGES 2
#define LF_SPEC_OCCLUSION 4 // bool: occlusion-aware dispersion (3 is the node's YUV switch)

// Which half-sets of the dispersion views a view belongs to (occlusion-aware dispersion): its column is right
// of the novel position's cell's left column, its row below the cell's top row; otherwise left, top.
#define LF_SIDE_RIGHT 1
#define LF_SIDE_BOTTOM 2

// Scans: the values of lf::ScanMethod (checked by Render/ShaderEnumChecks.hpp). The pyramid runs as two
// passes, the first with the value of ScanMethod::Pyramid.
#define LF_SCAN_BRUTE 0
#define LF_SCAN_EARLY 1
#define LF_SCAN_VARIABLE 2
#define LF_SCAN_VARIABLE_EARLY 3
#define LF_SCAN_RANDOM 4
#define LF_SCAN_TOP_DOWN 5
#define LF_SCAN_HIERARCHICAL 6
#define LF_SCAN_GRADIENT 7
#define LF_SCAN_PYRAMID 8
#define LF_SCAN_PYRAMID_COARSE LF_SCAN_PYRAMID // brute force on the coarse level, writes the hypothesis index
#define LF_SCAN_PYRAMID_REFINE 9               // +-refineSteps around the coarse index, full resolution

// Dispersion metrics: the values of lf::DispersionMetric.
#define LF_METRIC_VARIANCE 0
#define LF_METRIC_RANGE 1
#define LF_METRIC_ELEMENT_RANGE 2
#define LF_METRIC_MAD 3

// Out-of-image sampling: the values of lf::EdgeSampling.
#define LF_EDGE_CLAMP 0
#define LF_EDGE_MIRROR 1
#define LF_EDGE_BLEND 2
#define LF_EDGE_ALTERNATE 3

// How synthesis reads the views: the values of lf::Resampling.
#define LF_RESAMPLING_BILINEAR 0
#define LF_RESAMPLING_CUBIC 1

// Largest step of the variable-step scans, in hypotheses.
#define LF_VARIABLE_MAX_STEP 4

// Block sampling (DESIGN §2): the 5-tap pinwheel, in units of the block radius; a single tap is tap 0.
#define LF_PINWHEEL_TAP_COUNT 5
#define LF_PINWHEEL_TAPS                                                                                     \
    vec2(0.0f, 0.0f), vec2(-1.0f, 0.5f), vec2(0.5f, 1.0f), vec2(1.0f, -0.5f), vec2(-0.5f, -1.0f)
#ifdef __cplusplus
inline constexpr vec2 kPinwheelTaps[LF_PINWHEEL_TAP_COUNT] = {LF_PINWHEEL_TAPS};
#else
const vec2 kPinwheelTaps[LF_PINWHEEL_TAP_COUNT] = vec2[LF_PINWHEEL_TAP_COUNT](LF_PINWHEEL_TAPS);
#endif

// "No cost yet": larger than any dispersion.
#define LF_HUGE 3.4e38f

// The views one pass reads: x = array layer, y = grid column offset (c − c*), z = row offset
// (r − r*) already multiplied by ρ, w = shift-sum weight. Shift of a point of disparity d in that
// view: −d · (y, z) pixels.
struct ViewSet {
    vec4 views[LF_MAX_VIEWS];
};
LF_STATIC_ASSERT_SIZE(ViewSet, 256)

// The constants of a focus scan (scan_cost.h, scans.h read them from the global `gScan`). The renderer's
// focus_scan.comp takes them from its storage buffer (FocusScanUniforms); the node fills them from its
// NodeFrame; the CPU reference from Render/ScanSettings.hpp, which also fills the renderer's block. Laid
// out for std140 and C++ alike (16-byte members first, then 8, then 4).
struct ScanConstants {
    vec4 distance;  // colour distance: max over channels of distance[c] * |delta c| (w unused)
    vec2 levelSize; // px of the sampled level (the views, or the pyramid's coarse level); set per pass
    float rangeMin; // disparity of hypothesis 0
    float rangeMax; // disparity of the last hypothesis
    int hypotheses; // N
    float radius;   // block radius, in the px the includer's gatherTap expects
    int tapCount;   // 1 or LF_PINWHEEL_TAP_COUNT
    int viewCount;  // dispersion views
    uint flags;     // LF_FLAG_*
    float saddleSensitivity;
    float borderThreshold;
    float borderTolerance;
    int borderCheckCount;
    int earlySteps; // visits without a new best that end an early-terminating scan
    int gradientStarts;
    int refineSteps;        // pyramid: +- hypotheses around the coarse optimum
    float occlusionPenalty; // occlusion-aware dispersion: a half-set's cost is multiplied by this
    float tapSigma;         // edge-aware aggregation: tap weight exp(-d / tapSigma); 0 = plain mean
    vec2 pad;
};
LF_STATIC_ASSERT_SIZE(ScanConstants, 96)

// focus_scan.comp's storage buffer (std140; "Control values" above says why not a uniform block): the
// dispersion views, their sides (LF_SIDE_* of view 4i + j in viewSides[i][j]) and the scan's constants.
struct FocusScanUniforms {
    ViewSet viewSet;
    ivec4 viewSides[LF_MAX_VIEWS / 4];
    ScanConstants scan;
};
LF_STATIC_ASSERT_SIZE(FocusScanUniforms, 416)

// focus_scan.comp: one thread per focus-map texel, the scan's hypotheses in a loop; what differs between the
// pyramid's two passes (the rest is FocusScanUniforms). Counts are never specialisation constants: constant
// trip counts let drivers unroll hypotheses x taps x views into thousands of fetches, which costs minutes of
// shader compilation on lavapipe.
struct FocusScanPush {
    ivec2 mapSize;    // focus map texels (the coarse map's for LF_SCAN_PYRAMID_COARSE)
    vec2 mapToNative; // native px per map texel (the divisor; twice it for the coarse pass)
    float levelScale; // level px per native px: 1, or 0.5 on the pyramid's coarse level
    int pad0;
    vec2 pad1;
};
LF_STATIC_ASSERT_SIZE(FocusScanPush, 32)

// view_prepare.comp: the scan's own copy of the views, made once per renderer: converted to YUV and/or
// 2x down-sampled with the [1 3 3 1]/8 kernel (the pyramid's coarse level), as RGBA16F.
struct ViewPreparePush {
    ivec2 sourceSize;
    ivec2 targetSize;
    int toYuv;      // 1: convert RGB -> YUV (BT.601 full range, U and V centred on 0)
    int downsample; // 1: 2x down-sampled and blurred, else a copy
    int firstLayer; // layer of invocation z = 0 (the node prepares one streamed slot at a time)
    int pad;
};
LF_STATIC_ASSERT_SIZE(ViewPreparePush, 32)

// The focus-map filters: median3x3.comp, kuwahara.comp, snn.comp, weighted_median.comp (source ->
// destination, same size; the weighted median also reads the scan's guide colours).
struct MapFilterPush {
    ivec2 size;
    float guideSigma; // weighted_median.comp: FocusSettings::guideSigma
    float pad;
};
LF_STATIC_ASSERT_SIZE(MapFilterPush, 16)

// depth_of_field.comp: one separable pass of Alg. 5 along `axis` (Render/DepthOfFieldBlur.hpp).
struct DepthOfFieldPush {
    ivec2 outputSize;
    ivec2 mapSize;
    ivec2 axis; // (1, 0) or (0, 1)
    float focus;
    float range;
    float tapsPerDefocus;
    int maxTaps;
    vec2 pad;
};
LF_STATIC_ASSERT_SIZE(DepthOfFieldPush, 48)

// copy_texture.comp: one layer of the views copied to an image of the same size, one fetch per pixel;
// the reference cost against which synthesis from a given focus map is timed.
struct CopyPush {
    ivec2 size;
    vec2 nativeSize;
    int layer;
    int pad0;
    vec2 pad1;
};
LF_STATIC_ASSERT_SIZE(CopyPush, 32)

// synthesis.comp: shift-sum of the four nearest views at the focus map's value; read from its storage
// buffer after the ViewSet (see "Control values" above).
struct SynthesisParams {
    ivec2 outputSize;
    ivec2 mapSize;
    vec2 nativeSize;  // view size in px, for texture coordinates
    int edges;        // LF_EDGE_*: out-of-image sampling of the views
    float blendSigma; // occlusion-aware blending (view_blend.h); 0 = plain bilinear weights
    int resampling;   // LF_RESAMPLING_*: how the views are read at the shifted positions
    int pad0;
    vec2 pad1;
};
LF_STATIC_ASSERT_SIZE(SynthesisParams, 48)

// block_cost.comp: mean single-tap dispersion per 16 x 16 block and hypothesis (automatic range,
// best single focus); read from its storage buffer after the ViewSet (see "Control values" above).
struct BlockCostParams {
    ivec2 imageSize;
    int blocksX;
    int hypotheses;
};
LF_STATIC_ASSERT_SIZE(BlockCostParams, 16)

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
