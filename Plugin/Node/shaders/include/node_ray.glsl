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

// The disparities the part [tMin, tMax] of the ray can hold, intersected with the focus range.
vec2 disparityInterval(Ray ray, Coverage c) {
    float zNear = max(-(ray.origin.z + c.tMin * ray.direction.z), 0.0);
    float dHigh = zNear > 1e-9 ? disparityOfDepth(zNear) : 3.4e38;
    float dLow = -3.4e38;
    if (c.tMax < 3.0e38) {
        dLow = disparityOfDepth(max(-(ray.origin.z + c.tMax * ray.direction.z), 1e-9));
    }
    float lo = clamp(dLow, rays.rangeMin, rays.rangeMax);
    float hi = clamp(dHigh, rays.rangeMin, rays.rangeMax);
    return vec2(lo, max(lo, hi));
}

// The asset-space point of disparity d on the ray, kept inside [tMin, tMax].
vec3 pointOfDisparity(Ray ray, Coverage c, float d) {
    float t = clamp(rayAtDepth(ray, depthOfDisparity(d)), c.tMin, c.tMax);
    return ray.origin + t * ray.direction;
}

// Fade of a sample position leaving its view (0 fade width: clamp to the edge texel, weight 1).
float viewFade(vec2 uv) { return edgeFade(uv, vec2(0.0), rays.viewSize, rays.viewFadePixels); }

#endif
