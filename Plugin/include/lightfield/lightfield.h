/* The light field node's C ABI (DESIGN §3): for native-plugin hosts (Unity, Unreal, Godot) and any
 * language with a C FFI. Opaque handles, versioned create-info structs whose first member is their size,
 * result codes, a log callback, two-call enumeration; no exceptions or C++ types cross it.
 *
 * Conventions
 *   - Every struct passed in starts with `uint32_t size`: set it to sizeof(the struct). A size smaller than
 *     version 1 of the struct, or implausibly large (> 4096), gives LF_ERROR_STRUCT_SIZE.
 *   - Matrices are 16 floats, column-major (glm / GLSL order). Projections map to Vulkan clip space
 *     (x right, y down, depth 0..1, or 1..0 with reverse_z).
 *   - Every call returns an lf_result; on failure the handle's log callback receives one line naming the
 *     problem, and lf_last_error_message() returns it (the calling thread's latest error; this text is the
 *     only per-thread state of the library).
 *   - Handles are not thread-safe; use one node from one thread at a time.
 * See docs/c-api.md. */
#ifndef LIGHTFIELD_LIGHTFIELD_H
#define LIGHTFIELD_LIGHTFIELD_H

#include <stddef.h>
#include <stdint.h>
#include <vulkan/vulkan_core.h>

#if defined(_WIN32)
#define LF_API __declspec(dllexport)
#else
#define LF_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define LF_ABI_VERSION 1u

typedef struct lf_node_T* lf_node;     /* a render-graph node on the host's device */
typedef struct lf_asset_T* lf_asset;   /* a light field asset uploaded for a node */
typedef struct lf_runner_T* lf_runner; /* the hostless runner: own device and targets */
typedef uint32_t lf_instance;          /* a proxy instance of a node (0 is never valid) */

/* Codes -1 .. -3, -5 and -8 come from the ABI's own checks; the others are the category of the library's
 * error (docs/c-api.md, "Results"). A later version may add codes: treat any negative value as a failure. */
typedef enum lf_result {
    LF_SUCCESS = 0,
    LF_INCOMPLETE = 1, /* two-call enumeration: more items than the array holds; the array is filled */
    LF_ERROR_NULL_ARGUMENT = -1,
    LF_ERROR_INVALID_HANDLE = -2,
    LF_ERROR_STRUCT_SIZE = -3,
    LF_ERROR_INVALID_VALUE = -4,    /* a value out of range or inconsistent (a setting, size, format, id) */
    LF_ERROR_MISSING_RESOURCE = -5, /* a declared resource (target, camera) was not given */
    LF_ERROR_ASSET = -6,            /* the asset could not be read: missing, unreadable, corrupt, truncated */
    LF_ERROR_DEVICE = -7,           /* the Vulkan device was lost or failed */
    LF_ERROR_NOT_COMPILED = -8,
    LF_ERROR_OUT_OF_MEMORY = -9, /* host or device memory ran out */
    LF_ERROR_INTERNAL = -10,     /* a bug in the library (a broken invariant); the message names the place */
    LF_ERROR_UNSUPPORTED = -11   /* valid, but this build or device cannot do it (a format, a feature, a
                                    newer .lfa version, a codec FFmpeg lacks) */
} lf_result;

typedef enum lf_log_level {
    LF_LOG_DEBUG = 0,
    LF_LOG_INFO = 1,
    LF_LOG_WARNING = 2,
    LF_LOG_ERROR = 3
} lf_log_level;
typedef void (*lf_log_callback)(lf_log_level level, const char* message, void* user_data);

LF_API uint32_t lf_abi_version(void);
LF_API const char* lf_result_name(lf_result result);
LF_API const char* lf_last_error_message(void);

/* ---- What the host enables before it creates its device ------------------------------------------- */
typedef struct lf_requirements {
    uint32_t size;
    uint32_t api_version;            /* VK_API_VERSION_1_1 */
    VkQueueFlags queue_flags;        /* graphics | compute: the queue execute's command buffer runs on */
    uint32_t device_extension_count; /* names through lf_enumerate_device_extensions */
} lf_requirements;
LF_API lf_result lf_get_requirements(lf_requirements* requirements);
/* Two-call: names == NULL sets *count; else fills up to *count names and returns LF_INCOMPLETE if short. */
LF_API lf_result lf_enumerate_device_extensions(uint32_t* count, const char** names);

/* ---- Node ----------------------------------------------------------------------------------------- */
typedef struct lf_vulkan_handles {
    uint32_t size;
    VkInstance instance;
    VkPhysicalDevice physical_device;
    VkDevice device;
    uint32_t queue_family; /* supports graphics and compute (lf_requirements.queue_flags) */
    VkQueue queue;
    PFN_vkGetInstanceProcAddr get_instance_proc_addr; /* the node loads every Vulkan entry point through it */
    uint32_t api_version; /* the instance's, >= VK_API_VERSION_1_1; 0 = VK_API_VERSION_1_1 */
    uint32_t debug_utils; /* the instance enabled VK_EXT_debug_utils */
    /* Version 2 (a caller built against version 1 passes the smaller size: not enabled). */
    uint32_t fragment_stores; /* the device enabled fragmentStoresAndAtomics (the colour history needs it) */
} lf_vulkan_handles;

typedef struct lf_node_create_info {
    uint32_t size;
    const lf_vulkan_handles* vulkan;
    lf_log_callback log; /* may be NULL */
    void* log_user_data;
    uint32_t hypotheses;             /* live scan hypotheses, 2..256; 0 = default (32) */
    uint32_t hybrid_steps;           /* 1..16; 0 = default (2) */
    uint32_t fixed_point_iterations; /* 1..16; 0 = default (4) */
    /* Version 2 (a caller built against version 1 passes the smaller size: the default). Each ray's focus
     * chosen by the views' own disparity, for assets that carry it (docs/node.md "Per-view disparity"). */
    uint32_t has_view_disparity_tolerance; /* 1: use view_disparity_tolerance; 0: the default (0.5) */
    float view_disparity_tolerance;        /* hypothesis steps, 0..8; 0 = off: the focus map's value, and
                                              the node's assets neither decode nor upload that disparity */
} lf_node_create_info;
LF_API lf_result lf_node_create(const lf_node_create_info* info, lf_node* node);
/* The host must have finished every frame the node recorded. Destroying NULL does nothing. */
LF_API void lf_node_destroy(lf_node node);

/* ---- Live focus: the renderer's optimised focus pipeline along each ray (docs/node.md "Live scan") ---- */
/* Values of lf_focus_settings' enumerated fields (stored as uint32_t so the struct's layout is fixed). */
typedef enum lf_focus_method {
    LF_FOCUS_METHOD_PER_PIXEL = 0, /* the per-pixel scan */
    LF_FOCUS_METHOD_FIXED = 1      /* every pixel at fixed_focus */
} lf_focus_method;
typedef enum lf_focus_scan {
    LF_FOCUS_SCAN_BRUTE_FORCE = 0,
    LF_FOCUS_SCAN_EARLY_TERMINATION = 1,
    LF_FOCUS_SCAN_VARIABLE_STEP = 2,
    LF_FOCUS_SCAN_VARIABLE_STEP_EARLY = 3,
    LF_FOCUS_SCAN_RANDOM = 4,
    LF_FOCUS_SCAN_TOP_DOWN = 5,
    LF_FOCUS_SCAN_HIERARCHICAL = 6,
    LF_FOCUS_SCAN_GRADIENT_DESCENT = 7,
    LF_FOCUS_SCAN_PYRAMID = 8 /* default */
} lf_focus_scan;
typedef enum lf_focus_metric {
    LF_FOCUS_METRIC_VARIANCE = 0, /* default */
    LF_FOCUS_METRIC_TOTAL_RANGE = 1,
    LF_FOCUS_METRIC_ELEMENT_RANGE = 2,
    LF_FOCUS_METRIC_MEAN_ABSOLUTE_DIFFERENCE = 3
} lf_focus_metric;
typedef enum lf_focus_distance {
    LF_FOCUS_DISTANCE_CHEBYSHEV_RGB = 0, /* default */
    LF_FOCUS_DISTANCE_CHEBYSHEV_YUV = 1,
    LF_FOCUS_DISTANCE_LUMA = 2,
    LF_FOCUS_DISTANCE_WEIGHTED_YUV = 3 /* max(luma_weight |dY|, |dU|, |dV|) */
} lf_focus_distance;
typedef enum lf_focus_edges {
    LF_FOCUS_EDGES_CLAMP = 0,
    LF_FOCUS_EDGES_MIRROR = 1,
    LF_FOCUS_EDGES_BLEND = 2, /* default */
    LF_FOCUS_EDGES_ALTERNATE = 3
} lf_focus_edges;
typedef enum lf_focus_resampling {
    LF_FOCUS_RESAMPLING_BILINEAR = 0, /* the texture unit's linear filter (the node's default) */
    LF_FOCUS_RESAMPLING_CUBIC = 1     /* Catmull-Rom, 16 texels per view sample (the renderer's default) */
} lf_focus_resampling;
typedef enum lf_focus_block {
    LF_FOCUS_BLOCK_SINGLE = 0,
    LF_FOCUS_BLOCK_PINWHEEL5 = 1 /* default */
} lf_focus_block;
typedef enum lf_focus_filter {
    LF_FOCUS_FILTER_MEDIAN = 0,
    LF_FOCUS_FILTER_KUWAHARA = 1,
    LF_FOCUS_FILTER_SNN = 2,            /* symmetric nearest neighbour */
    LF_FOCUS_FILTER_WEIGHTED_MEDIAN = 3 /* 5 x 5, weighted by the views' consensus colours (guide_sigma) */
} lf_focus_filter;
#define LF_MAX_FOCUS_FILTERS 8u

/* What each field means: docs/method.md; lf_node_get_focus on a new node gives the defaults. The focus
 * range is the asset's; the map resolution is the instance's map_scale. */
typedef struct lf_focus_settings {
    uint32_t size;
    uint32_t method;           /* lf_focus_method */
    uint32_t hypotheses;       /* 2..256 */
    uint32_t scan;             /* lf_focus_scan */
    uint32_t dispersion;       /* lf_focus_metric */
    uint32_t colour_distance;  /* lf_focus_distance */
    float luma_weight;         /* LF_FOCUS_DISTANCE_WEIGHTED_YUV */
    uint32_t edges;            /* lf_focus_edges */
    uint32_t block;            /* lf_focus_block */
    float block_radius;        /* px at the views' resolution; 0 = automatic */
    uint32_t saddle_detection; /* 0 or 1 (brute force and pyramid) */
    float saddle_sensitivity;
    uint32_t border_detection; /* 0 or 1 (brute force and pyramid) */
    uint32_t border_check_count;
    float border_threshold;
    float border_tolerance;
    uint32_t early_termination_steps; /* early, variable-early and random scans */
    uint32_t gradient_starts;         /* gradient descent */
    uint32_t pyramid_refine_steps;    /* pyramid: ± full-resolution hypotheses around the coarse optimum */
    float fixed_focus;                /* LF_FOCUS_METHOD_FIXED: disparity px */
    uint32_t filter_count;            /* 0..LF_MAX_FOCUS_FILTERS, applied in order */
    uint32_t filters[LF_MAX_FOCUS_FILTERS]; /* lf_focus_filter */
    uint32_t sub_step;             /* 0 or 1: parabola through the best hypothesis and its neighbours */
    uint32_t occlusion_dispersion; /* 0 or 1: also cost each half-set of the four views, keep the cheapest */
    float occlusion_penalty;       /* 1..16: how much less a half-set must disperse to win */
    float tap_sigma;               /* 0..16: edge-aware block aggregation, 0 = off */
    float guide_sigma;             /* 0.001..16: LF_FOCUS_FILTER_WEIGHTED_MEDIAN's colour weight */
    float blend_sigma;             /* 0..16: occlusion-aware blending of the views, 0 = off */
    uint32_t resampling;           /* lf_focus_resampling: how the composite reads the views */
} lf_focus_settings;
/* The node's current live focus settings (the defaults until lf_node_set_focus). */
LF_API lf_result lf_node_get_focus(lf_node node, lf_focus_settings* settings);
/* Replaces them; a field out of range gives LF_ERROR_INVALID_VALUE naming it, and the node keeps its
 * settings. Frames in flight finish with the previous ones. */
LF_API lf_result lf_node_set_focus(lf_node node, const lf_focus_settings* settings);

typedef enum lf_resource_kind {
    LF_RESOURCE_COLOUR_TARGET = 0,
    LF_RESOURCE_DEPTH_TARGET = 1,
    LF_RESOURCE_CAMERA = 2
} lf_resource_kind;
typedef enum lf_resource_access {
    LF_ACCESS_READ = 1,
    LF_ACCESS_WRITE = 2,
    LF_ACCESS_READ_WRITE = 3
} lf_resource_access;

typedef struct lf_resource_desc {
    uint32_t size;
    char name[32];
    lf_resource_kind kind;
    lf_resource_access access;
    VkFormat format;             /* VK_FORMAT_UNDEFINED: any (until compiled) */
    VkImageLayout layout;        /* the layout it must be in, and is left in */
    VkPipelineStageFlags stages; /* stages and accesses the node uses it with */
    VkAccessFlags access_mask;
    uint32_t min_count;
    uint32_t max_count; /* cameras: 100 (a stereo pair, a multi-view display's quilt) */
} lf_resource_desc;
/* Two-call: resources == NULL sets *count; else fills up to *count (each element's size must be set). */
LF_API lf_result lf_node_enumerate_resources(lf_node node, uint32_t* count, lf_resource_desc* resources);

typedef struct lf_compile_info {
    uint32_t size;
    VkFormat colour_format; /* a colour format the device can blend into (else LF_ERROR_UNSUPPORTED) */
    VkFormat depth_format;  /* a depth format the device can attach (else LF_ERROR_UNSUPPORTED) */
    uint32_t reverse_z;     /* depth 1 near, 0 far; test GREATER */
} lf_compile_info;
LF_API lf_result lf_node_compile(lf_node node, const lf_compile_info* info);

/* ---- Assets --------------------------------------------------------------------------------------- */
typedef struct lf_asset_create_info {
    uint32_t size;
    const char* path; /* a light field folder (docs/datasets.md namings) or a cooked .lfa file (recognised by
                         its magic bytes; its stored focus maps serve the precomputed mode) */
    /* Overrides of the asset's metadata; 0 keeps the asset's value. */
    float fov_x;     /* radians */
    float spacing_x; /* metres */
    float spacing_y;
    float d0; /* px; used when has_d0 is set */
    uint32_t has_d0;
    uint32_t compute_cell_maps; /* compute per-cell focus maps in memory (precomputed / hybrid modes) */
    uint32_t resident_views;    /* GPU slots for views; 0 = every view (else streamed as frames need them) */
    /* Version 2 (a caller built against version 1 passes the smaller size: off). */
    uint32_t level_of_detail; /* make the views' mip chain and sample it by footprint (docs/node.md) */
} lf_asset_create_info;
LF_API lf_result lf_asset_create(lf_node node, const lf_asset_create_info* info, lf_asset* asset);
/* Instances keep the asset's data alive until they are destroyed. Destroying NULL does nothing. */
LF_API void lf_asset_destroy(lf_asset asset);

typedef struct lf_asset_info {
    uint32_t size;
    uint32_t columns, rows, width, height;
    float focus_min, focus_max; /* disparity px */
    uint64_t view_bytes;        /* device memory of the resident views, their pyramid level (and LOD chain) */
    uint64_t cell_map_bytes;    /* device memory of the per-cell focus maps */
    /* Version 2 (a caller built against version 1 passes the smaller size: not written). */
    uint64_t view_disparity_bytes; /* device memory of the views' own disparity (R16F, every view; a
                                      2-byte placeholder for an asset without it or a node with it off) */
} lf_asset_info;
LF_API lf_result lf_asset_get_info(lf_asset asset, lf_asset_info* info);

/* ---- Proxy instances ------------------------------------------------------------------------------ */
typedef enum lf_proxy { LF_PROXY_WINDOW = 0, LF_PROXY_BOX = 1 } lf_proxy;
typedef enum lf_focus_mode { LF_FOCUS_LIVE = 0, LF_FOCUS_PRECOMPUTED = 1, LF_FOCUS_HYBRID = 2 } lf_focus_mode;
/* The depth an instance writes (docs/node.md "Depth"). */
typedef enum lf_depth_mode {
    LF_DEPTH_EXACT = 0, /* the chosen point's depth, clamped inside the host's depth range (default) */
    LF_DEPTH_PROXY = 1, /* the proxy surface's depth, clamped likewise */
    LF_DEPTH_NONE = 2   /* a backdrop: no depth written, drawn behind all the host's geometry */
} lf_depth_mode;

typedef struct lf_instance_create_info {
    uint32_t size;
    lf_asset asset;
    lf_proxy proxy;
    lf_focus_mode focus;
    float model[16];        /* asset space -> world; all zero is taken as identity */
    float map_scale;        /* target px per focus-map texel, 1..16; 0 = 1 */
    float margin_cells;     /* proxy extent beyond the outer views, >= 0 */
    float fade_cells;       /* edge fade outside the grid, >= 0; 0 = clamp */
    float view_fade_pixels; /* >= 0: a view hands its weight to views that saw the point over this many px
                               inside its border (at least 1) */
    float box_depth;        /* m, >= 0; 0 = far end of the focus range */
    /* Version 2 (a caller built against version 1 passes the smaller size: LF_DEPTH_EXACT). */
    uint32_t depth_mode; /* lf_depth_mode */
} lf_instance_create_info;
LF_API lf_result lf_instance_create(lf_node node, const lf_instance_create_info* info, lf_instance* instance);
LF_API lf_result lf_instance_set_transform(lf_node node, lf_instance instance, const float model[16]);
/* Its resources are released once `frame` has completed. */
LF_API lf_result lf_instance_destroy(lf_node node, lf_instance instance, uint64_t frame);
LF_API lf_result lf_instance_memory(lf_node node, lf_instance instance, uint64_t* bytes);
/* Live and hybrid focus scan around the previous frame's focus, reprojected (docs/node.md "Temporal prior");
 * enabled 0 or 1. */
LF_API lf_result lf_instance_set_temporal_prior(lf_node node, lf_instance instance, uint32_t enabled);
/* Every focus mode: the colour shown in the previous frame, reprojected, blended into this frame's
 * (docs/node.md "Colour history"); enabled 0 or 1. Needs fragmentStoresAndAtomics
 * (lf_vulkan_handles.fragment_stores). */
LF_API lf_result lf_instance_set_colour_history(lf_node node, lf_instance instance, uint32_t enabled);
/* How every instance's temporal prior scans (the node's, for all its instances; docs/node.md "Temporal
 * prior"); lf_node_get_temporal on a new node gives the defaults. */
typedef struct lf_temporal_settings {
    uint32_t size;
    uint32_t steps;        /* 1..16: ± hypotheses (of the live scan's spacing) scanned around the prior */
    uint32_t iterations;   /* 1..16: fixed-point iterations of the reprojection */
    uint32_t follow_steps; /* 0..16: hypotheses followed down the cost past the window before the full scan */
    float cut_distance;    /* (0, 10]: a move beyond this fraction of the distance to the grid is a cut */
    float cut_angle;       /* (0, pi] radians: a turn beyond this is a cut */
    /* The colour history (lf_instance_set_colour_history; its cuts are the prior's). */
    float history_current_weight;  /* (0, 1]: the current frame's share of the blend */
    float history_depth_tolerance; /* (0, 1]: relative view-depth difference beyond which it is not used */
    float history_clamp_margin;    /* [0, 1]: widens the views' colour box it is clamped to (0) */
    /* Version 2 (a caller built against version 1 passes the smaller size: the node's value is kept). */
    uint32_t refresh_period; /* 0..64: a still camera's tiles take turns for the full scan over this many
                                frames, so its map becomes the full scan's (8); 0 = off */
    /* Version 3. */
    uint32_t scan_period; /* 1..64: a moving camera's tiles take turns for the narrow scan around the prior
                             over this many frames, the others keeping their settled prior (8); 1 = off */
} lf_temporal_settings;
LF_API lf_result lf_node_get_temporal(lf_node node, lf_temporal_settings* settings);
/* Replaces them; a value out of range gives LF_ERROR_INVALID_VALUE naming it, and the node keeps its
 * settings. */
LF_API lf_result lf_node_set_temporal(lf_node node, const lf_temporal_settings* settings);

/* ---- Execute -------------------------------------------------------------------------------------- */
typedef struct lf_view {
    uint32_t size;
    float view[16];         /* world -> camera (right-handed, looking along -Z) */
    float projection[16];   /* camera -> Vulkan clip space */
    VkImageView colour;     /* LF_RESOURCE_COLOUR_TARGET, in the declared layout */
    VkImageView depth;      /* LF_RESOURCE_DEPTH_TARGET */
    uint32_t width, height; /* of both targets */
    int32_t viewport_x, viewport_y;
    uint32_t viewport_width, viewport_height; /* 0: the whole target */
} lf_view;

typedef struct lf_execute_info {
    uint32_t size;
    VkCommandBuffer command_buffer; /* recording, outside a render pass */
    uint64_t frame;                 /* the host's frame number (increasing) */
    uint64_t completed_frame;       /* every frame <= this has finished on the GPU */
    uint32_t view_count;            /* 1 to 100: a stereo pair, a quilt's views (viewports of one target) */
    const lf_view* views;
    /* Version 2 (a caller built against version 1 passes the smaller size: no cut). */
    uint32_t camera_cut; /* a new shot: the instances' temporal priors are dropped (docs/node.md) */
} lf_execute_info;
/* Records only: never submits or waits. */
LF_API lf_result lf_node_execute(lf_node node, const lf_execute_info* info);

/* The camera that captured grid position (column, row) of an asset (on the plane, capture orientation);
 * 0 < near_plane < far_plane. */
LF_API lf_result lf_asset_capture_camera(lf_asset asset, float column, float row, float near_plane,
                                         float far_plane, uint32_t reverse_z, float view[16],
                                         float projection[16]);

/* ---- Hostless runner ------------------------------------------------------------------------------ */
typedef struct lf_runner_create_info {
    uint32_t size;
    uint32_t width, height; /* 1..8192 each */
    uint32_t device;        /* 0 auto, 1 GPU, 2 CPU (lavapipe) */
    uint32_t validation;    /* Vulkan validation layer */
    uint32_t reverse_z;
    lf_log_callback log;
    void* log_user_data;
} lf_runner_create_info;
LF_API lf_result lf_runner_create(const lf_runner_create_info* info, lf_runner* runner);
LF_API void lf_runner_destroy(lf_runner runner);
/* The runner's device, to create a node on it exactly as a host would. */
LF_API lf_result lf_runner_vulkan(lf_runner runner, lf_vulkan_handles* handles);
LF_API lf_result lf_runner_compile_info(lf_runner runner, lf_compile_info* info);

typedef struct lf_runner_camera {
    uint32_t size;
    float view[16];
    float projection[16];
} lf_runner_camera;
/* Clears, records node execute for the cameras (2: side by side), submits, waits, reads back. rgba
 * (width * height * 4 bytes) and depth (width * height floats) may be NULL. */
LF_API lf_result lf_runner_render(lf_runner runner, lf_node node, uint32_t camera_count,
                                  const lf_runner_camera* cameras, uint8_t* rgba, float* depth);
/* Validation messages (errors + warnings) counted on the runner's device so far. */
LF_API lf_result lf_runner_validation_messages(lf_runner runner, uint32_t* count);

#ifdef __cplusplus
}
#endif

#endif
