// The temporal prior of the focus pass (TemporalPrior.hpp): the previous frame's focus map, reprojected into
// the current frame. A disparity is a depth behind the camera plane (DESIGN §2), the same whichever ray sees
// the point, so the previous map is the depth of what each previous ray saw. For a current ray the prior is
// found as the precomputed mode reprojects its cell maps (parallax-mapping style): take a disparity, put its
// point on the current ray, project the point into the previous frame, read the previous map there, repeat.
// It is missing where the point falls beyond the previous map's edge or where the iteration does not settle (a
// disocclusion: the previous frame saw something else there); where the previous ray missed the proxy (new
// coverage at its edge) the neighbouring value it falls on is taken as a start, which the narrow scan checks.
// Needs `rays` (node_shared.h), node_ray.glsl, `gPixel`, and defines the previous map's bindings
// (LF_NODE_PRIOR_BINDING + 0, 1), the fallback list's (+ 4), the unfiltered map's (+ 5), the age maps'
// (+ 6: the previous frame's, + 7: written) and the previous unfiltered map's (+ 8).
#ifndef LF_NODE_TEMPORAL_PRIOR_GLSL
#define LF_NODE_TEMPORAL_PRIOR_GLSL

layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 0) uniform sampler2D previousMap;
// A storage buffer, as the focus pass' other blocks (node_focus.comp: lavapipe recompiles shaders whose
// branches read uniform buffers at every bind).
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 1, std140) readonly buffer PriorBlock { PriorRays priorRays; };

// The texels the narrow dispatch leaves to the fallback dispatch (temporal_prior.h).
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 4, std430) buffer PriorList {
    uvec4 priorListHeader; // groups x, y, z (the fallback's indirect dispatch), texels listed
    uint priorListTexels[];
};

// The scan's map before the filter chain (where priorRays.writeRaw): a still camera's next prior. The filtered
// map is not: around a texel the medians changed, the narrow scan finds a local minimum next to the filtered
// value again and again, so a still camera would never settle on the full scan's map (docs/node.md).
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 5, r32f) uniform writeonly image2D rawMap;

// The scan turns' ages (temporal_prior.h): how many frames running each texel's value was kept unscanned;
// and the previous frame's unfiltered map, where a kept value is read (a value read from the filtered map would
// go through the filter chain again every frame it is kept: up to 0.5 dB of seen PSNR on single frames of the
// 64 px window sweep).
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 6) uniform sampler2D previousAges;
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 7, r32f) uniform writeonly image2D ageMap;
layout(set = 0, binding = LF_NODE_PRIOR_BINDING + 8) uniform sampler2D previousRaw;
float gAge = 0.0; // this texel's: 0 once scanned, set by keepsPrior where it keeps its prior
// The age written for a texel that holds no scanned value (one far from the proxy's coverage stores the
// range's middle unscanned): a texel that falls on it later never keeps it.
const float kNeverKept = 65536.0;

// The order in which `texel`'s tile of tileSize² texels takes its turn, for the scan turns and the still
// camera's refresh alike (temporal_prior.h): the stride spreads one frame's tiles over the map.
int tileOrder(ivec2 texel, int tileSize) {
    ivec2 tile = texel / tileSize;
    return tile.x + LF_NODE_REFRESH_STRIDE * tile.y;
}

void storeRaw(ivec2 texel, float d) {
    if (priorRays.writeRaw != 0) {
        imageStore(rawMap, texel, vec4(d));
        imageStore(ageMap, texel, vec4(gAge));
    }
}

// Whether `texel` keeps its settled prior, the previous map's texel `source`, without the narrow scan: not its
// tile's turn (temporal_prior.h), and that value went fewer than scanPeriod frames unscanned (so no value
// drifts, resampled frame after frame). `kept`: its value before the filter chain.
bool keepsPrior(ivec2 texel, ivec2 source, vec2 interval, out float kept) {
    kept = 0.0;
    if (priorRays.scanPeriod <= 1 || priorRays.previousAges == 0) {
        return false; // off, or the previous frame scanned in full (and wrote no unfiltered map)
    }
    if ((tileOrder(texel, LF_NODE_SCAN_TILE) + priorRays.scanPhase) % priorRays.scanPeriod == 0) {
        return false; // this tile's turn
    }
    float age = texelFetch(previousAges, source, 0).r;
    if (age >= float(priorRays.scanPeriod)) {
        return false;
    }
    gAge = age + 1.0;
    kept = clamp(texelFetch(previousRaw, source, 0).r, interval.x, interval.y);
    return true;
}

// Whether a still camera's refresh gives `texel` the full scan this frame: its tile's turn (temporal_prior.h).
// After refreshPeriod still frames every texel has had one, and the narrow scan around the unfiltered map keeps
// each full scan's minimum, so the map is the full scan's.
bool refreshTurn(ivec2 texel) {
    if (priorRays.refreshPhase < 0 || priorRays.refreshPeriod <= 0) {
        return false;
    }
    return tileOrder(texel, LF_NODE_REFRESH_TILE) % priorRays.refreshPeriod == priorRays.refreshPhase;
}

// Leaves `texel` to the fallback dispatch.
void listForFullScan(ivec2 texel) {
    uint i = atomicAdd(priorListHeader.w, 1u);
    if (i % uint(LF_NODE_FOCUS_GROUP) == 0u) {
        atomicAdd(priorListHeader.x, 1u);
    }
    priorListTexels[i] = uint(texel.x) | (uint(texel.y) << 16u);
}

// The fallback dispatch's texel for this invocation; false past the end of the list.
bool listedTexel(out ivec2 texel) {
    uint i = gl_WorkGroupID.x * uint(LF_NODE_FOCUS_GROUP) + gl_LocalInvocationIndex;
    texel = ivec2(0);
    if (i >= priorListHeader.w) {
        return false;
    }
    uint packed = priorListTexels[i];
    texel = ivec2(packed & 0xffffu, packed >> 16u);
    return true;
}

// The previous map's texel under a target pixel of the previous frame, clamped to the map: false only beyond
// kPriorReach texels outside it (the rectangle moves with the camera; its edge texels hold the prior of a
// texel or two beyond, as good a start for the narrow scan as any, which checks it).
const float kPriorReach = 2.0;
bool previousTexel(vec2 pixel, out ivec2 texel) {
    vec2 t = floor((pixel - priorRays.rectOrigin) / priorRays.mapScale);
    texel = clamp(ivec2(t), ivec2(0), priorRays.mapSize - 1);
    return all(lessThanEqual(abs(t - vec2(texel)), vec2(kPriorReach)));
}

// Where the previous frame saw an asset-space point: its target pixel (false behind the previous camera).
bool previousPixel(vec3 p, out vec2 pixel) {
    vec4 q = priorRays.assetToClip * vec4(p, 1.0);
    pixel = (q.xy / max(q.w, 1e-9) * 0.5 + 0.5) * priorRays.viewportSize + priorRays.viewportOrigin;
    return q.w > 1e-9;
}

// The prior disparity of the current ray, clamped to its interval; false where it is missing. `settled`: a
// covered ray's fixed point, read from the previous map's texel `source` (else only a start for the scan);
// for a texel the proxy does not cover, that the previous map held its very pixel, `source` (there is no
// point to follow, and the value only feeds covered neighbours' filters and bilinear reads: it may be kept
// as a covered texel's is).
bool reprojectPrior(Ray ray, Coverage c, vec2 interval, out float prior, out bool settled, out ivec2 source) {
    ivec2 texel;
    bool inside = previousTexel(gPixel, texel);
    prior = inside ? clamp(texelFetch(previousMap, texel, 0).r, interval.x, interval.y) : 0.0;
    settled = false;
    source = texel;
    if (!c.valid) {
        ivec2 own = ivec2(floor((gPixel - priorRays.rectOrigin) / priorRays.mapScale));
        settled = inside && all(equal(own, texel));
        return true; // a texel the proxy does not cover only needs a value the map can be filtered with
    }
    float d = inside ? prior : 0.5 * (interval.x + interval.y);
    float step = 3.4e38;
    for (int i = 0; i < priorRays.iterations; ++i) {
        vec3 p = pointOfDisparity(ray, c, d);
        vec2 pixel;
        if (!previousPixel(p, pixel) || !previousTexel(pixel, texel)) {
            return false;
        }
        // The previous frame's ray towards the point missed the proxy (new coverage at its edge): the map's
        // value there is a neighbour's, a start for the narrow scan, which checks it, but no fixed point.
        if (!coverageOf(Ray(priorRays.camera, p - priorRays.camera)).valid) {
            prior = clamp(texelFetch(previousMap, texel, 0).r, interval.x, interval.y);
            return true;
        }
        float next = clamp(texelFetch(previousMap, texel, 0).r, interval.x, interval.y);
        step = abs(next - d);
        d = next;
        source = texel;
    }
    prior = d;
    settled = step <= priorRays.tolerance;
    return settled;
}

// Whether a texel the proxy does not cover keeps its own pixel's previous value, as the narrow scan would
// decide (reprojectPrior's `settled`, then keepsPrior), tested before the search for coverage around it,
// which costs more than keeping (a texel far from the coverage keeps too, then: nothing covered reads it).
bool keepsUncovered(ivec2 texel, out float kept) {
    kept = 0.0;
    ivec2 source;
    if (refreshTurn(texel) || !previousTexel(gPixel, source)) {
        return false;
    }
    ivec2 own = ivec2(floor((gPixel - priorRays.rectOrigin) / priorRays.mapScale));
    return all(equal(own, source)) && keepsPrior(texel, source, vec2(rays.rangeMin, rays.rangeMax), kept);
}

#endif
