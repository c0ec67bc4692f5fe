#version 450
// The node's composite pass: per target pixel, the ray against the proxy, the focus map's disparity (read
// bilinearly; it may be coarser than the target), the four nearest views blended at that 3D point, and a depth
// written to gl_FragDepth (the point's, the proxy surface's, or the far value for a backdrop; always inside
// the host's range), so the ordinary depth test composites it with the host's geometry.
// A view contributes only where it saw the point (inside its image): near its border its weight passes to the
// nearest view that saw it, and where none did the pixel fades (node_ray.glsl "captured aperture").
// Variant node_composite_fs_levels (LF_NODE_WITH_LEVELS, Plugin/CMakeLists.txt): an asset whose views have
// mip levels, sampled trilinearly at the level matching the pixel's footprint (view_levels.glsl).
// Views are resampled as the focus settings say (bilinear or Catmull-Rom) and weighted by the
// occlusion-aware agreement factors (view_blend.h, as the renderer's synthesis) where blend sigma is set.
// Assets with each view's own disparity (binding 4, view_disparity.glsl; docs/node.md "Per-view disparity"):
// every ray, the centre and each footprint ray, chooses its own focus by what its corner views saw, and a corner
// view that saw something in front of the point is left out of the blend.
// Variants node_composite_fs_history and _levels_history (LF_NODE_WITH_HISTORY): the instance's colour history
// steadies the blend (ColourHistory/colour_history.glsl).
// Variants *_vd (LF_NODE_WITH_VIEW_DISPARITY): only those choose each ray's focus by the views' own disparity;
// the others compile it out (view_disparity.glsl), so assets without it pay nothing for it.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"
#include "composite_params.h"

layout(set = 0, binding = 0) uniform sampler2DArray views;
// The per-item blocks are storage buffers, not uniform buffers or push constants: lavapipe (Mesa 22.3)
// recompiles, at every bind, a shader whose branches or loop bounds read push constants or uniform
// buffers (its uniform inlining; 100-250 ms a draw at 128 x 128, docs/node.md "Pass timestamps").
layout(set = 0, binding = 1, std140) readonly buffer RaysBlock { ProxyRays rays; };
layout(set = 0, binding = 8, std430) readonly buffer ParamsBlock { CompositeParams params; };
layout(set = 0, binding = 2) uniform sampler2D focusMap;
layout(set = 0, binding = 3, std430) readonly buffer SlotTable { int slotOf[]; };
layout(set = 0, binding = 4) uniform sampler2DArray viewDisparity; // each view's own (view_disparity.glsl)

layout(location = 0) out vec4 colour;

#include "colour_distance.h"
#include "edges.glsl"
#include "node_ray.glsl"
#ifdef LF_NODE_WITH_LEVELS
#include "view_levels.glsl"
float gLevel; // the views' level whose texels match this pixel at the point's depth
#endif

vec3 viewSample(float layer, vec2 at, int edges) {
#ifdef LF_NODE_WITH_LEVELS
    return sampleViewAtLod(views, layer, at, rays.viewSize, gLevel, edges);
#else
    return resampleView(views, layer, at, rays.viewSize, edges, params.resampling);
#endif
}

#include "view_blend.h"
#include "view_disparity.glsl"
#ifdef LF_NODE_WITH_HISTORY
#include "colour_history.glsl" // variants node_composite_fs_history*: the colour history (temporal's)
#endif

float sampleMap(vec2 position) {
    ivec2 size = rays.mapSize;
    vec2 f = position - 0.5;
    vec2 base = floor(f);
    vec2 a = f - base;
    ivec2 i0 = clamp(ivec2(base), ivec2(0), size - 1);
    ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), size - 1);
    float top = mix(texelFetch(focusMap, i0, 0).r, texelFetch(focusMap, ivec2(i1.x, i0.y), 0).r, a.x);
    float bottom = mix(texelFetch(focusMap, ivec2(i0.x, i1.y), 0).r, texelFetch(focusMap, i1, 0).r, a.x);
    return mix(top, bottom, a.y);
}

// The four corner views' samples of the point of disparity d on the ray: p, each corner's colour and its
// weight (x / weights: also the colour history's inputs). False where the ray misses the proxy or crosses the
// box empty.
bool cornersAt(Ray ray, Coverage c, float d, out vec3 p, out vec3 x[4], out vec4 weights, out vec4 visible) {
    if (!c.valid || beyondBoxOf(ray, c, d)) {
        return false; // beyond the box: the ray crosses it empty, the host's scene behind it shows
    }
    p = pointOfDisparity(ray, c, d);
    vec4 cell = gridCell(c.position);
    visible = cornerVisibility(p, cell);
    int edges = params.edges;
    // Each of the cell's four views contributes its bilinear weight where it saw the point, handing it over
    // to its corner of the cell slid into the views that did as the point nears its image border; a share no
    // view can take is lost, and the pixel fades by it (DESIGN §3 "Captured aperture": no stretched edge
    // texels).
    float band = apertureBand();
    Aperture aperture = apertureOf(p, band);
    for (int i = 0; i < 4; ++i) {
        vec4 corner = cellCorner(cell, i);
        vec2 at = projectIntoView(p, corner.y, corner.z);
        float seen = corner.x >= 0.0 ? seenAt(at, band) : 0.0;
        vec3 own = seen > 0.0 ? viewSample(corner.x, at, edges) : vec3(0.0);
        x[i] = seen * own;
        weights[i] = corner.w * seen;
        vec2 other;
        if (seen < 1.0 && seeingCorner(aperture, cell, i, other)) {
            float layer = float(slotOf[int(other.y * rays.gridSize.x + other.x)]);
            x[i] += (1.0 - seen) * viewSample(layer, projectIntoView(p, other.x, other.y), edges);
            weights[i] = corner.w;
        } else if (seen > 0.0) {
            x[i] = own; // the share no view can take is lost: the pixel fades by it
        }
    }
    return true;
}

// The corners' blend (agreement-weighted where blend sigma is set; without the corners that saw something in
// front of the point where `visible` says so, unless that leaves none): the colour shown and its coverage, the
// proxy's edge fade times the share of the views that saw the point. False where no view's weight is left.
bool blendCorners(Coverage c, vec3 x[4], vec4 weights, vec4 visible, out vec3 shown, out float alpha) {
    vec4 keep = vec4(greaterThan(weights, vec4(0.0)));
    vec4 agreement = agreementWeights(x[0], x[1], x[2], x[3], weights, keep, params.blendSigma);
    if (dot(weights * agreement, visible) <= 1e-4) {
        visible = vec4(1.0);
    }
    vec3 sum = vec3(0.0);
    float weight = 0.0;  // of the views, agreement included: normalises the colour
    float covered = 0.0; // of the views, agreement not included: an outlier view does not fade the pixel
    for (int i = 0; i < 4; ++i) {
        sum += weights[i] * agreement[i] * visible[i] * x[i];
        weight += weights[i] * agreement[i] * visible[i];
        covered += weights[i];
    }
    if (weight <= 1e-4) {
        return false;
    }
    shown = sum / weight;
    alpha = c.alpha * min(covered, 1.0);
    return true;
}

// One footprint ray (a target position between pixel centres) at disparity d, or at the candidate its corner
// views bear out (view_disparity.glsl): its colour, coverage, point and where it enters the proxy.
bool footprintRay(vec2 position, float d, FocusCandidates f, out vec3 shown, out float alpha, out vec3 p,
                  out vec3 surface) {
    Ray ray = rayThrough(position);
    Coverage c = coverageOf(ray);
    surface = ray.origin + c.tMin * ray.direction;
    vec3 x[4];
    vec4 weights, visible;
    d = chooseFocus(ray, c, d, f);
    return cornersAt(ray, c, d, p, x, weights, visible) && blendCorners(c, x, weights, visible, shown, alpha);
}

// Where the footprint's rays go (NodeSettings::footprintSamples): with 4, a 2 x 2 box at +-1/4 px; with 16,
// the cells of a 4 x 4 box, the four of a rotated grid first (one in each row and column), so that where those
// four agree the pixel takes them alone (kFootprintAgreement) and every other pixel all 16.
const int kFootprintOrder[16] = int[16](4, 2, 11, 13, 0, 1, 3, 5, 6, 7, 8, 9, 10, 12, 14, 15);
vec2 footprintOffset(int i, int samples) {
    if (samples == 4) {
        return vec2((i & 1) != 0 ? 0.25 : -0.25, (i & 2) != 0 ? 0.25 : -0.25);
    }
    int cell = kFootprintOrder[i];
    return (vec2(float(cell % 4), float(cell / 4)) + 0.5) / 4.0 - 0.5;
}
// 16 rays: the first four stand for the pixel where all or none meet the proxy and their colours lie within
// this of each other in every channel (a pixel with no edge in it). 0.02 / 0.05 / 0.1 gave the box orbit
// 40.87 / 40.52 / 40.42 dB median, 0.69 / 0.70 / 0.70 % off (docs/benchmarks.md "Issue 11, session 10").
const float kFootprintAgreement = 0.05;

void main() {
    vec2 pixel = gl_FragCoord.xy;
    Ray ray = rayThrough(pixel);
    Coverage c = coverageOf(ray);
    vec2 mapPosition = (pixel - rays.rectOrigin) / rays.mapScale;
    float d = sampleMap(mapPosition);
    FocusCandidates candidates = focusCandidates(mapPosition);
    float centreD = chooseFocus(ray, c, d, candidates);
    bool footprint = params.footprintSamples > 1;
#ifdef LF_NODE_WITH_LEVELS
    // With 4 (16) rays a pixel, each filters half (a quarter of) the pixel's footprint.
    float share = params.footprintSamples == 16 ? 0.25 : footprint ? 0.5 : 1.0;
    gLevel = viewLevelAt(share * viewLevelSpread(pixel), -pointOfDisparity(ray, c, d).z);
#endif
    vec3 shown, p, x[4];
    float alpha;
    vec4 weights, visible;
    bool hit = cornersAt(ray, c, centreD, p, x, weights, visible) && blendCorners(c, x, weights, visible, shown, alpha);
    vec3 surface = ray.origin + c.tMin * ray.direction; // where the ray enters the proxy
    if (footprint) {
        // The pixel's footprint (docs/node.md "Footprint samples"): a 2 x 2 or 4 x 4 box of rays at the pixel's
        // focus (each at its own, chosen among the pixel's candidates, where the asset has per-view disparity),
        // the filter a supersampled frame has, so a pixel that spans several view texels, fine print or a
        // silhouette is filtered rather than point-sampled. A ray that misses the proxy or crosses the box
        // empty adds neither colour nor coverage. Near the captured aperture's border the centre ray's fade
        // stands for the whole pixel (a ray just past the border would fade a pixel the views saw).
        vec3 sum = vec3(0.0);
        float covered = 0.0;
        float hits = 0.0;
        vec3 lo = vec3(1.0e9), hi = vec3(-1.0e9);
        int taken = params.footprintSamples;
        for (int i = 0; i < params.footprintSamples; ++i) {
            vec3 spread = hi - lo;
            bool allOrNone = hits == 0.0 || hits == 4.0;
            if (i == 4 && allOrNone && max(max(spread.r, spread.g), spread.b) <= kFootprintAgreement) {
                taken = 4;
                break;
            }
            vec2 offset = footprintOffset(i, params.footprintSamples);
            vec3 sampleColour, sampleP, sampleSurface;
            float sampleAlpha;
            if (footprintRay(pixel + offset, d, candidates, sampleColour, sampleAlpha, sampleP, sampleSurface)) {
                lo = min(lo, sampleColour);
                hi = max(hi, sampleColour);
                sum += sampleAlpha * sampleColour;
                covered += sampleAlpha;
                hits += 1.0;
                // The depth written: the centre's point or surface, else a footprint ray's (the centre may
                // miss the proxy: its surface is then no point of it).
                p = hit ? p : sampleP;
                surface = hit ? surface : sampleSurface;
            }
        }
        alpha = hit ? alpha * hits / float(taken) : covered / float(taken);
#ifdef LF_NODE_WITH_HISTORY
        if (!hit) { // the centre ray gives the history nothing
            weights = vec4(0.0);
            for (int i = 0; i < 4; ++i) {
                x[i] = vec3(0.0);
            }
        }
#endif
        hit = covered > 1e-4;
        shown = hit ? sum / covered : shown;
    }
    if (!hit) {
        discard;
    }
    // The depth of the chosen point or of the proxy's surface (where the ray enters it), kept inside the
    // host's range: content beyond the far plane (a backdrop) or before the near plane never disappears.
    vec4 clip = rays.assetToClip * vec4(params.depthMode == LF_NODE_DEPTH_PROXY ? surface : p, 1.0);
    float depth = clip.w > 0.0 ? clip.z / clip.w : params.depthNear;
    gl_FragDepth = clamp(depth, params.depthMin, params.depthMax);
#ifdef LF_NODE_WITH_HISTORY
    shown = resolveColourHistory(pixel, p, shown, x, weights);
#endif
    colour = vec4(shown, alpha);
}
