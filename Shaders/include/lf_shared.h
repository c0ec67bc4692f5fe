// Structs and constants shared by the GLSL passes and the C++ that feeds them. Include from GLSL
// (after #version) or from C++; sizes are checked with static_assert on the C++ side.
#ifndef LF_SHARED_H
#define LF_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::shader {
using uint = std::uint32_t;
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using ivec2 = glm::ivec2;
#define LF_STATIC_ASSERT_SIZE(type, size)                                                                    \
    static_assert(sizeof(type) == (size), #type " layout drifted from GLSL");
#else
#define LF_STATIC_ASSERT_SIZE(type, size)
#endif

#define LF_MAX_VIEWS 16
#define LF_SCAN_GROUP 8
#define LF_BLOCK_SIZE 16

// Flags of FocusScanPush::flags.
#define LF_FLAG_SADDLE 1u
#define LF_FLAG_BORDER 2u

// Specialisation constants of focus_scan.comp (ids) and their values: the variant switches, folded away by
// the driver. Never loop trip counts (those are push constants, see FocusScanPush).
#define LF_SPEC_SCAN 0
#define LF_SPEC_METRIC 1
#define LF_SPEC_EDGES 2

// Scans, in the order of lf::ScanMethod; the pyramid runs as two passes.
#define LF_SCAN_BRUTE 0
#define LF_SCAN_EARLY 1
#define LF_SCAN_VARIABLE 2
#define LF_SCAN_VARIABLE_EARLY 3
#define LF_SCAN_RANDOM 4
#define LF_SCAN_TOP_DOWN 5
#define LF_SCAN_HIERARCHICAL 6
#define LF_SCAN_GRADIENT 7
#define LF_SCAN_PYRAMID_COARSE 8 // brute force on the coarse level, writes the hypothesis index
#define LF_SCAN_PYRAMID_REFINE 9 // +-refineSteps around the coarse index, full resolution

// Dispersion metrics, in the order of lf::DispersionMetric.
#define LF_METRIC_VARIANCE 0
#define LF_METRIC_RANGE 1
#define LF_METRIC_ELEMENT_RANGE 2
#define LF_METRIC_MAD 3

// Out-of-image sampling, in the order of lf::EdgeSampling.
#define LF_EDGE_CLAMP 0
#define LF_EDGE_MIRROR 1
#define LF_EDGE_BLEND 2
#define LF_EDGE_ALTERNATE 3

// Largest step of the variable-step scans, in hypotheses.
#define LF_VARIABLE_MAX_STEP 4

// The views one pass reads: x = array layer, y = grid column offset (c − c*), z = row offset
// (r − r*) already multiplied by ρ, w = shift-sum weight. Shift of a point of disparity d in that
// view: −d · (y, z) pixels.
struct ViewSet {
    vec4 views[LF_MAX_VIEWS];
};
LF_STATIC_ASSERT_SIZE(ViewSet, 256)

// focus_scan.comp: one thread per focus-map texel, the scan's hypotheses in a loop. Counts are push
// constants, not specialisation constants: constant trip counts let drivers unroll hypotheses x taps x views
// into thousands of fetches, which costs minutes of shader compilation on lavapipe.
struct FocusScanPush {
    ivec2 mapSize;    // focus map texels (the coarse map's for LF_SCAN_PYRAMID_COARSE)
    vec2 mapToNative; // native px per map texel (the divisor; twice it for the coarse pass)
    float rangeMin;   // disparity of hypothesis 0
    float rangeMax;   // disparity of the last hypothesis
    float radius;     // block-sampling radius, native px
    uint flags;       // LF_FLAG_*
    float saddleSensitivity;
    float borderThreshold;
    float borderTolerance;
    int borderCheckCount;
    int hypotheses;   // N >= 2
    int viewCount;    // 4 or 16
    int tapCount;     // 1 or 5
    float levelScale; // level px per native px: 1, or 0.5 on the pyramid's coarse level
    vec4 distance;    // colour distance: max over channels of distance[c] * |delta c| (w unused)
    int earlySteps;   // visits without a new best that end an early-terminating scan
    int gradientStarts;
    int refineSteps; // pyramid: +- hypotheses around the coarse optimum
    int pad;
};
LF_STATIC_ASSERT_SIZE(FocusScanPush, 96)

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

// The focus-map filters: median3x3.comp, kuwahara.comp, snn.comp (source -> destination, same size).
struct MapFilterPush {
    ivec2 size;
};
LF_STATIC_ASSERT_SIZE(MapFilterPush, 8)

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

// synthesis.comp: shift-sum of the four nearest views at the focus map's value.
struct SynthesisPush {
    ivec2 outputSize;
    ivec2 mapSize;
    vec2 nativeSize; // view size in px, for texture coordinates
    int edges;       // LF_EDGE_*: out-of-image sampling of the views
    int pad;
};
LF_STATIC_ASSERT_SIZE(SynthesisPush, 32)

// block_cost.comp: mean single-tap dispersion per 16 x 16 block and hypothesis (automatic range,
// best single focus).
struct BlockCostPush {
    ivec2 imageSize;
    int blocksX;
    int hypotheses;
};
LF_STATIC_ASSERT_SIZE(BlockCostPush, 16)

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
