// Each composite ray's focus chosen by what the views themselves saw (docs/node.md "Per-view disparity"), for
// assets that carry each grid view's own disparity (binding `viewDisparity`, layer r·S + c; NodeAsset). The
// focus scan picks a pixel's disparity by the views' colour agreement, which a far surface the colours tie
// with the near one fools (a silhouette's near limb dropped to the background); the views' own disparity
// cannot be tied. Expects `rays` (node_ray.glsl), `params` (CompositeParams) and `viewDisparity`.
#ifndef LF_NODE_VIEW_DISPARITY_GLSL
#define LF_NODE_VIEW_DISPARITY_GLSL

#ifndef LF_NODE_WITH_VIEW_DISPARITY
// The variants without it (an asset without per-view disparity, or the setting 0; CompositePass.cpp): the
// same calls, each what the full code gives when off, so such assets draw exactly as before at none of its
// cost.
struct FocusCandidates {
    bool differ;
};

FocusCandidates focusCandidates(vec2 mapPosition) {
    return FocusCandidates(false);
}

float chooseFocus(Ray ray, Coverage c, float d, FocusCandidates f) {
    return d;
}

vec4 cornerVisibility(vec3 p, vec4 cell) {
    return vec4(1.0);
}

bool beyondBoxOf(Ray ray, Coverage c, float d) {
    return beyondBox(ray, c, d);
}

#else

bool viewDisparityOn() {
    return params.viewDisparityTolerance > 0.0;
}

// The disparity a stored code stands for: its place in the asset's focus range, shifted to [-0.5, 0.5]
// (Node/ViewDisparityTexture.hpp, decodeViewDisparity), so it is already inside the range, whose far end stands
// for "no geometry" (−d0).
vec4 ownDisparity(vec4 code) {
    return rays.rangeMin + (code + 0.5) * (rays.rangeMax - rays.rangeMin);
}

// View (column, row)'s own disparity at its texel holding `at` (view px).
float ownDisparityAt(vec2 at, vec2 cr) {
    int layer = int(cr.y * rays.gridSize.x + cr.x);
    ivec2 size = textureSize(viewDisparity, 0).xy;
    ivec2 texel = clamp(ivec2(floor(at / float(params.viewDisparityDivisor))), ivec2(0), size - 1);
    return ownDisparity(texelFetch(viewDisparity, ivec3(texel, layer), 0)).r;
}

// What view (column, row) saw where the point of disparity d on the ray projects into it, among the 2 x 2
// texels around the projection (so a point at its own silhouette is not judged by the neighbouring texel):
// x: one of them holds d within the tolerance (the view saw this point); y: every one is farther (the view
// saw through the point: it is free space); z: every one is nearer (the view saw something in front:
// occluded); w: the agreeing texel's own disparity (d where none agrees). All 0 where the point is outside
// the view.
vec4 viewVerdict(vec3 p, float d, vec2 cr) {
    vec2 at = projectIntoView(p, cr.x, cr.y);
    if (any(lessThan(at, vec2(0.0))) || any(greaterThan(at, rays.viewSize))) {
        return vec4(0.0, 0.0, 0.0, d);
    }
    float layer = cr.y * rays.gridSize.x + cr.x;
    // No geometry is −d0 (infinitely far): the range's far end stands for it, as it does in the scan.
    vec4 own = ownDisparity(textureGather(viewDisparity, vec3(at / rays.viewSize, layer), 0));
    float tolerance = params.viewDisparityTolerance;
    vec4 difference = own - d;
    vec4 distance = abs(difference);
    float closest = min(min(distance.x, distance.y), min(distance.z, distance.w));
    float value = distance.x == closest   ? own.x
                  : distance.y == closest ? own.y
                  : distance.z == closest ? own.z
                                          : own.w;
    bool agrees = closest <= tolerance;
    return vec4(agrees ? 1.0 : 0.0, all(lessThan(difference, vec4(-tolerance))) ? 1.0 : 0.0,
                all(greaterThan(difference, vec4(tolerance))) ? 1.0 : 0.0, agrees ? value : d);
}

// The point of disparity d on the ray (not clamped into the proxy: the views are asked about that depth).
vec3 pointAtDisparity(Ray ray, float d) {
    return ray.origin + rayAtDepth(ray, depthOfDisparity(d)) * ray.direction;
}

// How well the ray's corner views bear out disparity d: `score`, the views that saw it less twice those that
// saw through it (free space is stronger evidence than a view that simply saw it, since the nearest surface
// is what all the others saw); `through` and `agreeing`, those counts; `refined`, the agreeing views' own
// disparity, averaged (d where none agrees).
struct Support {
    float score;
    float through;
    float agreeing;
    float refined;
};

// Adds view cr's verdict on the point p of disparity d to s (`sum`: the agreeing views' own disparity).
void addVerdict(inout Support s, inout float sum, vec3 p, float d, vec2 cr) {
    vec4 verdict = viewVerdict(p, d, cr);
    s.score += verdict.x - 2.0 * verdict.y;
    s.through += verdict.y;
    sum += verdict.x * verdict.w;
    s.agreeing += verdict.x;
}

// s with `refined` set from `sum`, the agreeing views' own disparity (d where none agrees).
Support withRefined(Support s, float sum, float d) {
    s.refined = s.agreeing > 0.0 ? sum / s.agreeing : d;
    return s;
}

// The support of the ray's four corner views.
Support viewSupport(Ray ray, vec4 cell, float d) {
    vec3 p = pointAtDisparity(ray, d);
    Support s = Support(0.0, 0.0, 0.0, d);
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        addVerdict(s, sum, p, d, cellCorner(cell, i).yz);
    }
    return withRefined(s, sum, d);
}

// The support of the nearest views that see the point of disparity d (the cell slid into the point's
// aperture, as the blend slides it: node_ray.glsl seeingCorner), for a ray whose corner views confirm
// nothing.
Support seeingViewSupport(Ray ray, vec4 cell, float d) {
    vec3 p = pointAtDisparity(ray, d);
    Aperture a = apertureOf(p, apertureBand());
    Support s = Support(0.0, 0.0, 0.0, d);
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        vec2 cr;
        if (seeingCorner(a, cell, i, cr)) {
            addVerdict(s, sum, p, d, cr);
        }
    }
    return withRefined(s, sum, d);
}

// A surface on the ray: some corner view saw the point and none saw through it.
bool isSurface(Support s) {
    return s.agreeing > 0.0 && s.through == 0.0;
}

// The focus map's 3 x 3 texels around a pixel: the candidates every ray of the pixel chooses among.
struct FocusCandidates {
    float value[9];
    bool differ; // they span more than the tolerance (else every ray keeps the map's value)
};

FocusCandidates focusCandidates(vec2 mapPosition) {
    FocusCandidates f;
    ivec2 texel = clamp(ivec2(floor(mapPosition)), ivec2(0), rays.mapSize - 1);
    float lo = 3.4e38, hi = -3.4e38;
    for (int k = 0; k < 9; ++k) {
        ivec2 at = clamp(texel + ivec2(k % 3 - 1, k / 3 - 1), ivec2(0), rays.mapSize - 1);
        f.value[k] = texelFetch(focusMap, at, 0).r;
        lo = min(lo, f.value[k]);
        hi = max(hi, f.value[k]);
    }
    f.differ = viewDisparityOn() && hi - lo > params.viewDisparityTolerance;
    return f;
}

// The depth (along −Z, asset space) where the ray leaves the proxy.
float exitDepth(Ray ray, Coverage c) {
    return -(ray.origin.z + c.tMax * ray.direction.z);
}

// The view disparity along the ray's part inside the box, near to far: from its entry (clamped to the range's
// near end) to its exit.
vec2 boxDisparities(Ray ray, Coverage c) {
    float near = disparityInterval(ray, c).y;
    return vec2(near, clamp(disparityOfDepth(exitDepth(ray, c)), rays.rangeMin, near));
}

// The first surface view cr shows along the ray between disparities `range` (near, far): a march through the
// view's own disparity, one step per 2 view px its projection moves (the projection of the point at disparity
// d is affine in d, so even steps in d are even steps in the view), to the first step where the ray passes
// from in front of the view's surface to behind it; the crossing (secant) is taken if the view saw it
// (viewVerdict), else the step's end, else the march goes on (a crossing behind an occluding edge of the
// view). −3.4e38 where there is none. The fixed point (chooseFocus) cannot find this surface where the ray is
// steep against the view: its projection moves tens of px per disparity px there, and the iteration jumps
// across the surface.
float firstSurfaceOfView(Ray ray, vec2 range, vec2 cr) {
    const float stepPx = 2.0;
    const int maxSteps = 128;
    vec2 from = projectIntoView(pointAtDisparity(ray, range.x), cr.x, cr.y);
    vec2 to = projectIntoView(pointAtDisparity(ray, range.y), cr.x, cr.y);
    int n = int(
        clamp(ceil(length(to - from) / (stepPx * float(params.viewDisparityDivisor))), 1.0, float(maxSteps)));
    float previousD = range.x;
    float previousF = -1.0;
    bool previousInside = false;
    for (int k = 0; k <= n; ++k) {
        float d = mix(range.x, range.y, float(k) / float(n));
        vec3 p = pointAtDisparity(ray, d);
        vec2 at = projectIntoView(p, cr.x, cr.y);
        bool inside = all(greaterThanEqual(at, vec2(0.0))) && all(lessThanEqual(at, rays.viewSize));
        float f =
            inside ? ownDisparityAt(at, cr) - d : -1.0; // > 0: the ray's point is behind the view's surface
        if (inside && previousInside && previousF < 0.0 && f >= 0.0) {
            float crossing = previousD + (d - previousD) * previousF / (previousF - f);
            if (viewVerdict(pointAtDisparity(ray, crossing), crossing, cr).x > 0.0) {
                return crossing;
            }
            if (viewVerdict(p, d, cr).x > 0.0) {
                return d;
            }
        }
        previousD = d;
        previousF = f;
        previousInside = inside;
    }
    return -3.4e38;
}

// For a ray whose corner views confirm no candidate: the nearest surface among the map's value d, its 3 x 3
// and the seeing views' own surfaces (firstSurfaceOfView in the views slid into the aperture of d's point)
// that the nearest views seeing each candidate's point saw and none saw through; refined to their disparity.
// Where the ray meets the camera plane columns outside the grid (the box seen from its side), its corner
// views are the grid's edge and the point lies outside their images; the views that see it are across the
// grid. Asked only here: asked everywhere, far candidates gain the support of views that see past the box
// (docs/benchmarks.md). False where none is.
bool seenSurface(Ray ray, Coverage c, vec4 cell, float d, FocusCandidates f, out float focus) {
    float candidates[13];
    candidates[0] = d;
    for (int k = 0; k < 9; ++k) {
        candidates[k + 1] = f.value[k];
    }
    int count = 10;
    Aperture a = apertureOf(pointAtDisparity(ray, d), apertureBand());
    vec2 range = boxDisparities(ray, c);
    for (int i = 0; i < 4; ++i) {
        vec2 cr;
        if (seeingCorner(a, cell, i, cr)) {
            float own = firstSurfaceOfView(ray, range, cr);
            if (own > -3.0e38) {
                candidates[count++] = own;
            }
        }
    }
    float surface = -3.4e38;
    for (int k = 0; k < count; ++k) {
        Support s = seeingViewSupport(ray, cell, candidates[k]);
        if (isSurface(s) && candidates[k] > surface) {
            surface = candidates[k];
            focus = s.refined;
        }
    }
    return surface > -3.0e38;
}

// The ray's focus (docs/node.md "Per-view disparity"): among the map's own value d, its 3 x 3 candidates and
// the corner views' own surfaces along the ray, the nearest surface (isSurface: the first one the ray meets
// hides every farther one); where the corner views confirm none, the nearest surface the views that see the
// point saw (seenSurface), and for a ray outside the grid that surface first; else the candidate the corner
// views bear out best (ties to d, then to the candidate nearest d); then moved to the agreeing views' own
// disparity. d itself where the candidates do not differ and the ray is inside the grid. (The variants measured
// on the way, each step alone: docs/benchmarks.md, issue 11's box, sessions 8 and 10.)
float chooseFocus(Ray ray, Coverage c, float d, FocusCandidates f) {
    // A ray that meets the camera plane outside the grid (the box seen from its side) is asked even where the
    // map's candidates agree: its corner views are the grid's edge, which see its points from far off their
    // own rays, and a focus map that settled on one wrong surface there agrees with itself.
    bool outsideGrid =
        any(lessThan(c.position, vec2(0.0))) || any(greaterThan(c.position, vec2(rays.gridSize) - 1.0));
    if ((!f.differ && !(viewDisparityOn() && outsideGrid)) || !c.valid) {
        return d;
    }
    vec4 cell = gridCell(c.position);
    float best = d;
    Support bestSupport = viewSupport(ray, cell, d);
    float surface = -3.4e38, surfaceRefined = d;
    if (isSurface(bestSupport)) {
        surface = d;
        surfaceRefined = bestSupport.refined;
    }
    for (int k = 0; k < 9; ++k) {
        Support s = viewSupport(ray, cell, f.value[k]);
        if (isSurface(s) && f.value[k] > surface) {
            surface = f.value[k];
            surfaceRefined = s.refined;
        }
        bool better = s.score > bestSupport.score + 1e-3 ||
                      (s.score > bestSupport.score - 1e-3 && abs(f.value[k] - d) < abs(best - d));
        if (better) {
            best = f.value[k];
            bestSupport = s;
        }
    }
    // Each corner view's own surface along the ray: the fixed point d = D_v(projection of the point at d)
    // from the map's value (two steps), scored as the map's candidates are.
    for (int i = 0; i < 4; ++i) {
        vec2 cr = cellCorner(cell, i).yz;
        float dv = d;
        for (int n = 0; n < 2; ++n) {
            dv = ownDisparityAt(projectIntoView(pointAtDisparity(ray, dv), cr.x, cr.y), cr);
        }
        Support s = viewSupport(ray, cell, dv);
        if (isSurface(s) && dv > surface) {
            surface = dv;
            surfaceRefined = s.refined;
        }
        if (s.score > bestSupport.score + 1e-3) {
            best = dv;
            bestSupport = s;
        }
    }
    // Outside the grid the views that see the point choose first, not only where the corner views confirm
    // nothing: a surface the grid's edge views bear out is not the nearest the ray meets there (the orbit at
    // +45..+55 degrees, where the book's face was drawn with the table behind it: 25.26 / 24.70 dB, 3.00 % off
    // -> 31.52 / 29.33 dB, 1.00 %; docs/benchmarks.md "Issue 11, session 10").
    float seen;
    if ((surface < -3.0e38 || outsideGrid) && seenSurface(ray, c, cell, d, f, seen)) {
        return seen;
    }
    return surface > -3.0e38 ? surfaceRefined : bestSupport.refined;
}

// Whether disparity d lies beyond where the ray leaves the box: exactly, where the views' own disparity chose
// it (that focus is the views' depth, not the scan's hypothesis, so beyondBox's slack of a hypothesis step
// would draw the content just past the box's side, which the box clips: the box's table past its side face,
// seen from ±60°), else beyondBox's test.
bool beyondBoxOf(Ray ray, Coverage c, float d) {
    if (!viewDisparityOn()) {
        return beyondBox(ray, c, d);
    }
    return rays.proxy == LF_NODE_PROXY_BOX && depthOfDisparity(d) > exitDepth(ray, c) + 1e-6;
}

// Which of the four corner views saw the point p of the ray's focus (1) or something in front of it (0: the
// blend leaves them out, docs/node.md); every one 1 when off or when none saw it.
vec4 cornerVisibility(vec3 p, vec4 cell) {
    if (!viewDisparityOn()) {
        return vec4(1.0);
    }
    float d = clamp(disparityOfDepth(-p.z), rays.rangeMin, rays.rangeMax);
    vec4 visible;
    for (int i = 0; i < 4; ++i) {
        visible[i] = 1.0 - viewVerdict(p, d, cellCorner(cell, i).yz).z;
    }
    return visible;
}

#endif // LF_NODE_WITH_VIEW_DISPARITY

#endif
