// Host-camera rays against the light field's camera plane (DESIGN §3), shared by the focus pass and the
// composite pass. Expects a uniform `rays` of type ProxyRays (node_shared.h) and a buffer `slotOf[]` giving each grid view's
// layer in the array of resident views (views are streamed into slots).
#ifndef LF_NODE_RAY_GLSL
#define LF_NODE_RAY_GLSL

struct Ray {
    vec3 origin;    // asset space
    vec3 direction; // not normalised; t = 1 is one unit of this vector
};

// The ray through a target pixel position (pixel centres at .5). The direction is linear in the pixel
// (homogeneous unprojection without the divide), so block taps can offset it cheaply.
Ray rayThrough(vec2 pixel) {
    vec2 ndc = (pixel - rays.viewportOrigin) / rays.viewportSize * 2.0 - 1.0;
    vec4 q = rays.clipToAsset * vec4(ndc, 0.5, 1.0);
    vec3 origin = rays.camera;
    vec3 direction = (q.xyz - origin * q.w) * sign(q.w);
    return Ray(origin, direction);
}

float gridCentreColumn() { return 0.5 * (rays.gridSize.x - 1.0); }
float gridCentreRow() { return 0.5 * (rays.gridSize.y - 1.0); }

// Grid position (c*, r*) of an asset-space point on the plane.
vec2 gridPosition(vec3 p) {
    return vec2(p.x / rays.spacing.x + gridCentreColumn(), -p.y / rays.spacing.y + gridCentreRow());
}

// Depth in front of the plane (metres, > 0) of a disparity, and back: z = Δx·fx / (d + d0).
float depthOfDisparity(float d) { return rays.spacing.x * rays.focalLength / max(d + rays.d0, 1e-6); }
float disparityOfDepth(float z) { return rays.spacing.x * rays.focalLength / max(z, 1e-9) - rays.d0; }

// The ray parameter where the ray is `z` metres in front of the camera plane (asset z = −z).
float rayAtDepth(Ray ray, float z) { return (-z - ray.origin.z) / ray.direction.z; }

// Pixel position (centres at .5) of an asset-space point in the grid camera at (column, row): pinhole at the
// camera's position, capture orientation, principal point shifted by d0 so that depth Δx·fx/d0 has zero
// disparity. On the plane with the capture orientation this is exactly the shift-sum p − d·(c − c*, ρ(r − r*)).
vec2 projectIntoView(vec3 p, float column, float row) {
    float z = max(-p.z, 1e-9);
    float dc = column - gridCentreColumn();
    float dr = row - gridCentreRow();
    vec2 camera = vec2(dc * rays.spacing.x, -dr * rays.spacing.y);
    vec2 principal = 0.5 * rays.viewSize + rays.d0 * vec2(dc, rays.rowRatio * dr);
    return principal + rays.focalLength * vec2(p.x - camera.x, camera.y - p.y) / z;
}

// The four corners of the grid cell of (c*, r*) (positions outside are clamped onto the grid), as
// Core/Grid.cpp nearestFourViews does. xy: the cell's lower column and row; zw: the fractions.
vec4 gridCell(vec2 position) {
    vec2 counts = rays.gridSize;
    vec2 clamped = clamp(position, vec2(0.0), counts - 1.0);
    vec2 lower = min(floor(clamped), counts - 2.0);
    return vec4(lower, clamped - lower);
}

// Layer (slot), column, row and bilinear weight of corner i (0: lower-left, 1: +column, 2: +row, 3: both).
vec4 cellCorner(vec4 cell, int i) {
    vec2 offset = vec2(float(i & 1), float(i >> 1));
    vec2 weights = mix(1.0 - cell.zw, cell.zw, offset);
    vec2 cr = cell.xy + offset;
    return vec4(float(slotOf[int(cr.y * rays.gridSize.x + cr.x)]), cr, weights.x * weights.y);
}

// Where the ray shows the light field. `tMin`/`tMax` bound the part of the ray the content may occupy
// (the box interior; for the window, everything behind the plane); `alpha` is the edge fade.
struct Coverage {
    bool valid;
    vec2 position; // (c*, r*) where the ray's line meets the plane (unclamped)
    float tMin;
    float tMax;
    float alpha;
};

// The captured aperture (DESIGN §3): which grid views saw a point. View (c, r) sees p at
// u = u0 − d·dc, v = v0 − ρ·d·dr (dc, dr: offsets from the grid centre, d: p's disparity), so along a row the
// projection moves linearly with the column, and the columns whose image holds p form an interval, as do
// the rows. `band` px: a view sees p fully only this far inside its border (its weight fades over the band).
struct Aperture {
    vec2 lo; // lowest column, row (continuous) that sees p fully
    vec2 hi; // highest
};

Aperture apertureOf(vec3 p, float band) {
    float z = max(-p.z, 1e-9);
    float d = disparityOfDepth(z);
    vec2 centre = vec2(gridCentreColumn(), gridCentreRow());
    vec2 at0 = 0.5 * rays.viewSize + rays.focalLength * vec2(p.x, -p.y) / z; // seen from the grid centre
    vec2 slope = -d * vec2(1.0, rays.rowRatio);                              // px per column, row
    vec2 lo = vec2(band), hi = rays.viewSize - band;
    Aperture a = Aperture(vec2(0.0), rays.gridSize - 1.0);
    for (int k = 0; k < 2; ++k) {
        if (abs(slope[k]) < 1e-6) {
            if (at0[k] < lo[k] || at0[k] > hi[k]) {
                a.lo[k] = 1e9; // no view sees it
            }
            continue;
        }
        float e0 = (lo[k] - at0[k]) / slope[k], e1 = (hi[k] - at0[k]) / slope[k];
        a.lo[k] = max(a.lo[k], min(e0, e1) + centre[k]);
        a.hi[k] = min(a.hi[k], max(e0, e1) + centre[k]);
    }
    return a;
}

// How fully a view sees the sample at `at` (its px): 1 at least `band` px inside its image, 0 at the border.
float seenAt(vec2 at, float band) {
    vec2 inside = min(at, rays.viewSize - at);
    return clamp(min(inside.x, inside.y) / band, 0.0, 1.0);
}

// The band of seenAt: the instance's view fade, at least a pixel (a view never stretches its edge texels).
float apertureBand() { return max(rays.viewFadePixels, 1.0); }

// Along one axis of the grid: the index that takes the place of `index` (a corner of the cell whose lower
// index is `lower` and whose other corner is `span` indices on) among the indices [lo, hi] that see the point:
// the cell slid into that span, so its two corners stay two distinct views (as far apart as the span allows),
// or the one index when only one sees it. False when none does.
bool slideIntoAperture(float index, float lower, float span, float lo, float hi, out float slid) {
    lo = ceil(lo - 1e-4);
    hi = floor(hi + 1e-4);
    if (hi - lo >= span) {
        slid = index - lower + clamp(lower, lo, hi - span);
    } else if (hi - lo >= 1.0) {
        slid = index == lower ? lo : hi;
    } else {
        slid = clamp(index, lo, hi);
    }
    return lo <= hi;
}

// Corner i of the cell with lower corner `lower` and corners `span` apart, slid into the aperture (both axes):
// a view that sees p fully, resident; false when none.
bool seeingCornerOf(Aperture a, vec2 lower, vec2 span, int i, out vec2 cr) {
    vec2 own = lower + vec2(float(i & 1), float(i >> 1)) * span;
    bool found = slideIntoAperture(own.x, lower.x, span.x, a.lo.x, a.hi.x, cr.x) &&
                 slideIntoAperture(own.y, lower.y, span.y, a.lo.y, a.hi.y, cr.y);
    return found && slotOf[int(cr.y * rays.gridSize.x + cr.x)] >= 0;
}

// Corner i of `cell` (gridCell) slid into the aperture.
bool seeingCorner(Aperture a, vec4 cell, int i, out vec2 cr) { return seeingCornerOf(a, cell.xy, vec2(1.0), i, cr); }

// Fade factor of a distance outside [lo, hi] over `width` (0: a hard edge that keeps everything, i.e. clamp).
float edgeFade(vec2 position, vec2 lo, vec2 hi, float width) {
    vec2 outside = max(lo - position, vec2(0.0)) + max(position - hi, vec2(0.0));
    if (width <= 0.0) {
        return 1.0;
    }
    return clamp(1.0 - max(outside.x, outside.y) / width, 0.0, 1.0);
}

Coverage coverageOf(Ray ray) {
    Coverage c = Coverage(false, vec2(0.0), 0.0, 0.0, 0.0);
    float margin = rays.marginCells;
    vec2 lo = vec2(-margin);
    vec2 hi = rays.gridSize - 1.0 + margin;
    if (ray.direction.z >= -1e-12) {
        return c; // parallel to the plane or looking back out of the scene
    }
    float tPlane = -ray.origin.z / ray.direction.z;
    c.position = gridPosition(ray.origin + tPlane * ray.direction);
    if (rays.proxy == LF_NODE_PROXY_WINDOW) {
        if (ray.origin.z < -1e-6 || any(lessThan(c.position, lo)) || any(greaterThan(c.position, hi))) {
            return c;
        }
        c.tMin = tPlane;
        c.tMax = 3.4e38;
    } else {
        // The box: the grid's extent (with the margin) from the plane to `box depth` behind it.
        vec3 halfExtent = vec3(0.5 * (rays.gridSize - 1.0 + 2.0 * margin) * rays.spacing, 0.5 * rays.boxDepth);
        vec3 centre = vec3(0.0, 0.0, -0.5 * rays.boxDepth);
        vec3 inverse = 1.0 / ray.direction;
        vec3 t0 = (centre - halfExtent - ray.origin) * inverse;
        vec3 t1 = (centre + halfExtent - ray.origin) * inverse;
        vec3 tNear = min(t0, t1);
        vec3 tFar = max(t0, t1);
        c.tMin = max(max(max(tNear.x, tNear.y), tNear.z), 0.0);
        c.tMax = min(min(tFar.x, tFar.y), tFar.z);
        if (c.tMax <= c.tMin) {
            return c;
        }
    }
    c.alpha = edgeFade(c.position, vec2(0.0), rays.gridSize - 1.0, rays.fadeCells);
    c.valid = c.alpha > 0.0;
    return c;
}

// The disparities the ray can hold from where it enters the proxy to the focus range's far end. For a box the
// scan runs on past where the ray leaves it, so content the views saw beyond the box (a backdrop seen past
// its sides or its back) is recognised as such and left to the host (beyondBox) instead of being forced onto
// the box's faces, where the views disagree about it (ghosts).
vec2 disparityInterval(Ray ray, Coverage c) {
    float zNear = max(-(ray.origin.z + c.tMin * ray.direction.z), 0.0);
    float dHigh = zNear > 1e-9 ? disparityOfDepth(zNear) : 3.4e38;
    float lo = rays.rangeMin;
    float hi = clamp(dHigh, rays.rangeMin, rays.rangeMax);
    return vec2(lo, max(lo, hi));
}

// Whether disparity d lies beyond where the ray leaves the box (by more than 2 % in depth, a little over a
// hypothesis step of the default scan): what the ray sees there is not the box's content.
bool beyondBox(Ray ray, Coverage c, float d) {
    if (rays.proxy != LF_NODE_PROXY_BOX) {
        return false;
    }
    float zExit = -(ray.origin.z + c.tMax * ray.direction.z);
    return depthOfDisparity(d) > 1.02 * zExit + 1e-6;
}

// The asset-space point of disparity d on the ray, kept inside [tMin, tMax].
vec3 pointOfDisparity(Ray ray, Coverage c, float d) {
    float t = clamp(rayAtDepth(ray, depthOfDisparity(d)), c.tMin, c.tMax);
    return ray.origin + t * ray.direction;
}


#endif
