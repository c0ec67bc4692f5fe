// Each composite ray's focus chosen by what the views themselves saw (docs/node.md "Per-view disparity"), for
// assets that carry each grid view's own disparity (binding `viewDisparity`, layer r·S + c; NodeAsset). The
// focus scan picks a pixel's disparity by the views' colour agreement, which a far surface the colours tie
// with the near one fools (a silhouette's near limb dropped to the background); the views' own disparity
// cannot be tied. Expects `rays` (node_ray.glsl), `params` (CompositeParams) and `viewDisparity`.
#ifndef LF_NODE_VIEW_DISPARITY_GLSL
#define LF_NODE_VIEW_DISPARITY_GLSL

bool viewDisparityOn() {
    return params.viewDisparityTolerance > 0.0;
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
    vec4 own =
        clamp(textureGather(viewDisparity, vec3(at / rays.viewSize, layer), 0), rays.rangeMin, rays.rangeMax);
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

// How well the ray's corner views bear out disparity d: the views that saw it, less twice those that saw
// through it (free space is stronger evidence than a view that simply saw it, since the nearest surface is
// what all the others saw); `refined`: the agreeing views' own disparity, averaged (d where none agrees).
float gThrough;  // of the latest viewSupport: the views that saw through the point
float gAgreeing; // and those that saw it
float viewSupport(Ray ray, vec4 cell, float d, out float refined) {
    vec3 p = pointAtDisparity(ray, d);
    float score = 0.0;
    float sum = 0.0;
    float agreeing = 0.0;
    gThrough = 0.0;
    for (int i = 0; i < 4; ++i) {
        vec4 verdict = viewVerdict(p, d, cellCorner(cell, i).yz);
        score += verdict.x - 2.0 * verdict.y;
        gThrough += verdict.y;
        sum += verdict.x * verdict.w;
        agreeing += verdict.x;
    }
    refined = agreeing > 0.0 ? sum / agreeing : d;
    gAgreeing = agreeing;
    return score;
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

// The ray's focus (docs/node.md "Per-view disparity"): among the map's own value d, its 3 x 3 candidates and
// (LF_NODE_VIEW_DISPARITY_VIEWS) the corner views' own surfaces along the ray, the nearest that some corner
// view saw and none saw through (LF_NODE_VIEW_DISPARITY_FIRST), else the one they bear out best (ties to d,
// then to the candidate nearest d); with LF_NODE_VIEW_DISPARITY_REFINE then moved to the agreeing views' own
// disparity. d itself where the candidates do not differ.
float chooseFocus(Ray ray, Coverage c, float d, FocusCandidates f) {
    if (!f.differ || !c.valid) {
        return d;
    }
    vec4 cell = gridCell(c.position);
    float refined;
    float best = d;
    float bestRefined;
    float bestScore = viewSupport(ray, cell, d, bestRefined);
    // The nearest candidate some view saw and none saw through: a surface on the ray, so the first one the
    // ray meets hides every farther one (LF_NODE_VIEW_DISPARITY_FIRST).
    bool first = (params.viewDisparityMode & LF_NODE_VIEW_DISPARITY_FIRST) != 0;
    float surface = -3.4e38, surfaceRefined = d;
    if (gAgreeing > 0.0 && gThrough == 0.0) {
        surface = d;
        surfaceRefined = bestRefined;
    }
    for (int k = 0; k < 9; ++k) {
        float score = viewSupport(ray, cell, f.value[k], refined);
        if (gAgreeing > 0.0 && gThrough == 0.0 && f.value[k] > surface) {
            surface = f.value[k];
            surfaceRefined = refined;
        }
        bool better =
            score > bestScore + 1e-3 || (score > bestScore - 1e-3 && abs(f.value[k] - d) < abs(best - d));
        if (better) {
            best = f.value[k];
            bestScore = score;
            bestRefined = refined;
        }
    }
    if ((params.viewDisparityMode & LF_NODE_VIEW_DISPARITY_VIEWS) != 0) {
        // Each corner view's own surface along the ray: the fixed point d = D_v(projection of the point at d)
        // from the map's value (two steps), scored as the map's candidates are.
        for (int i = 0; i < 4; ++i) {
            vec2 cr = cellCorner(cell, i).yz;
            float layer = cr.y * rays.gridSize.x + cr.x;
            float dv = d;
            for (int n = 0; n < 2; ++n) {
                vec2 at = projectIntoView(pointAtDisparity(ray, dv), cr.x, cr.y);
                ivec2 size = textureSize(viewDisparity, 0).xy;
                ivec2 texel =
                    clamp(ivec2(floor(at / float(params.viewDisparityDivisor))), ivec2(0), size - 1);
                dv = clamp(texelFetch(viewDisparity, ivec3(texel, int(layer)), 0).r, rays.rangeMin,
                           rays.rangeMax);
            }
            float score = viewSupport(ray, cell, dv, refined);
            if (gAgreeing > 0.0 && gThrough == 0.0 && dv > surface) {
                surface = dv;
                surfaceRefined = refined;
            }
            if (score > bestScore + 1e-3) {
                best = dv;
                bestScore = score;
                bestRefined = refined;
            }
        }
    }
    if (first && surface > -3.0e38) {
        best = surface;
        bestRefined = surfaceRefined;
    }
    return (params.viewDisparityMode & LF_NODE_VIEW_DISPARITY_REFINE) != 0 ? bestRefined : best;
}

// Which of the four corner views saw the point p of the ray's focus (1) or something in front of it (0: the
// blend leaves them out, docs/node.md); every one 1 when off or when none saw it.
vec4 cornerVisibility(vec3 p, vec4 cell) {
    if (!viewDisparityOn() || (params.viewDisparityMode & LF_NODE_VIEW_DISPARITY_OCCLUSION) == 0) {
        return vec4(1.0);
    }
    float d = clamp(disparityOfDepth(-p.z), rays.rangeMin, rays.rangeMax);
    vec4 visible;
    for (int i = 0; i < 4; ++i) {
        visible[i] = 1.0 - viewVerdict(p, d, cellCorner(cell, i).yz).z;
    }
    return visible;
}

#endif
