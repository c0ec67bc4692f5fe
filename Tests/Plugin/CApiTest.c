/* Drives the node end to end through the C ABI, in C: a hostless runner's device, a node created on it as a
 * host would, reflection by two-call enumeration, compile, an asset from a folder, a window instance, mono
 * and stereo frames read back; then misuse (NULL handles, wrong struct sizes, missing resources, corrupt
 * assets), each of which must return its error code with a message, never crash.
 * Usage: lf_c_api_test LIGHT_FIELD_FOLDER COOKED_LFA SCRATCH_FOLDER (the .lfa: the folder cooked with focus
 * maps) */
#include "lightfield/lightfield.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define SIZE 64

static int failures = 0;
static int errorsLogged = 0;

static void onLog(lf_log_level level, const char* message, void* user) {
    (void)user;
    if (level >= LF_LOG_ERROR) {
        ++errorsLogged;
        fprintf(stderr, "  [log] %s\n", message);
    }
}

#define EXPECT(condition)                                                                                    \
    do {                                                                                                     \
        if (!(condition)) {                                                                                  \
            fprintf(stderr, "%s:%d: FAILED: %s\n", __FILE__, __LINE__, #condition);                          \
            ++failures;                                                                                      \
        }                                                                                                    \
    } while (0)

/* The call must fail with `code` and leave a message containing `text`. */
#define EXPECT_ERROR(call, code, text)                                                                       \
    do {                                                                                                     \
        lf_result result_ = (call);                                                                          \
        const char* message_ = lf_last_error_message();                                                      \
        if (result_ != (code) || strstr(message_, (text)) == NULL) {                                         \
            fprintf(stderr, "%s:%d: FAILED: %s gave %s \"%s\", expected %s with \"%s\"\n", __FILE__,         \
                    __LINE__, #call, lf_result_name(result_), message_, #code, text);                        \
            ++failures;                                                                                      \
        }                                                                                                    \
    } while (0)

#define REQUIRE_OK(call)                                                                                     \
    do {                                                                                                     \
        lf_result result_ = (call);                                                                          \
        if (result_ != LF_SUCCESS) {                                                                         \
            fprintf(stderr, "%s:%d: %s gave %s: %s\n", __FILE__, __LINE__, #call, lf_result_name(result_),   \
                    lf_last_error_message());                                                                \
            return 1;                                                                                        \
        }                                                                                                    \
    } while (0)

static void writeFile(const char* path, const char* text) {
    FILE* file = fopen(path, "wb");
    if (file) {
        fputs(text, file);
        fclose(file);
    }
}

static lf_asset_create_info assetInfo(const char* path) {
    lf_asset_create_info info;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    info.path = path;
    info.fov_x = 0.8f;
    info.spacing_x = 0.1f;
    info.spacing_y = 0.1f;
    info.d0 = 3.0f;
    info.has_d0 = 1;
    return info;
}

/* Copies `name` from folder `from` into folder `to` (the test's light field into a scratch folder). */
static int copyFile(const char* from, const char* to, const char* name) {
    char source[4200], target[4200];
    snprintf(source, sizeof source, "%s/%s", from, name);
    snprintf(target, sizeof target, "%s/%s", to, name);
    FILE* in = fopen(source, "rb");
    FILE* out = fopen(target, "wb");
    int ok = in && out;
    char buffer[4096];
    size_t n;
    while (ok && (n = fread(buffer, 1, sizeof buffer, in)) > 0)
        ok = fwrite(buffer, 1, n, out) == n;
    if (in)
        fclose(in);
    if (out)
        fclose(out);
    return ok;
}

/* The test's 3 x 3 light field with each view's own depth (docs/datasets.md "Per-view depth"): every view
 * at `metres` everywhere, one PFM per view (little-endian: scale -1). */
static int folderWithDepth(const char* from, const char* to, float metres) {
    char path[4200];
    mkdir(to, 0755);
    snprintf(path, sizeof path, "%s/depth", to);
    mkdir(path, 0755);
    int ok = copyFile(from, to, "lightfield.json");
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            char name[32];
            snprintf(name, sizeof name, "%d_%d.png", r, c);
            ok = ok && copyFile(from, to, name);
            snprintf(path, sizeof path, "%s/depth/%d_%d.pfm", to, r, c);
            FILE* pfm = fopen(path, "wb");
            ok = ok && pfm;
            if (pfm) {
                fprintf(pfm, "Pf\n%d %d\n-1\n", SIZE, SIZE);
                for (int i = 0; i < SIZE * SIZE; ++i)
                    ok = ok && fwrite(&metres, sizeof metres, 1, pfm) == 1;
                fclose(pfm);
            }
        }
    return ok;
}

/* Pixels of the frame that show the light field: colour differs from the black clear colour and the depth
 * was written (< 1, the standard-depth clear value). */
static int coveredPixels(const unsigned char* rgba, const float* depth, int count) {
    int covered = 0;
    for (int i = 0; i < count; ++i)
        if ((rgba[i * 4] | rgba[i * 4 + 1] | rgba[i * 4 + 2]) != 0 && depth[i] < 1.0f)
            ++covered;
    return covered;
}

/* A host's dispatch table that simulates what a test device cannot do on demand (a host may hand the node
 * its own vkGetInstanceProcAddr; the node loads every entry point through it): a device lost, or a result
 * no correct call gets, while pipelines are created; device memory running out; a colour format the
 * device cannot blend into. The failures happen above the validation layer, which never sees them. */
static PFN_vkGetInstanceProcAddr realGetInstanceProcAddr;
static PFN_vkGetDeviceProcAddr realGetDeviceProcAddr;
static PFN_vkCreateGraphicsPipelines realCreateGraphicsPipelines;
static PFN_vkAllocateMemory realAllocateMemory;
static PFN_vkGetPhysicalDeviceFormatProperties realGetFormatProperties;
static VkResult simulatedPipelineResult = VK_SUCCESS; /* returned by vkCreateGraphicsPipelines instead */
static int simulateOutOfMemory = 0;
static VkFormat simulatedUnsupported = VK_FORMAT_UNDEFINED; /* reported without any format feature */

static VKAPI_ATTR VkResult VKAPI_CALL simulatedCreateGraphicsPipelines(
    VkDevice device, VkPipelineCache cache, uint32_t count, const VkGraphicsPipelineCreateInfo* infos,
    const VkAllocationCallbacks* allocator, VkPipeline* pipelines) {
    if (simulatedPipelineResult != VK_SUCCESS) {
        for (uint32_t i = 0; i < count; ++i)
            pipelines[i] = VK_NULL_HANDLE;
        return simulatedPipelineResult;
    }
    return realCreateGraphicsPipelines(device, cache, count, infos, allocator, pipelines);
}

static VKAPI_ATTR VkResult VKAPI_CALL simulatedAllocateMemory(VkDevice device,
                                                              const VkMemoryAllocateInfo* info,
                                                              const VkAllocationCallbacks* allocator,
                                                              VkDeviceMemory* memory) {
    if (simulateOutOfMemory) {
        *memory = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    return realAllocateMemory(device, info, allocator, memory);
}

static VKAPI_ATTR void VKAPI_CALL simulatedFormatProperties(VkPhysicalDevice physicalDevice, VkFormat format,
                                                            VkFormatProperties* properties) {
    realGetFormatProperties(physicalDevice, format, properties);
    if (format == simulatedUnsupported)
        memset(properties, 0, sizeof *properties);
}

static VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL simulatedGetDeviceProcAddr(VkDevice device,
                                                                           const char* name) {
    PFN_vkVoidFunction real = realGetDeviceProcAddr(device, name);
    if (strcmp(name, "vkCreateGraphicsPipelines") == 0) {
        realCreateGraphicsPipelines = (PFN_vkCreateGraphicsPipelines)real;
        return (PFN_vkVoidFunction)simulatedCreateGraphicsPipelines;
    }
    if (strcmp(name, "vkAllocateMemory") == 0) {
        realAllocateMemory = (PFN_vkAllocateMemory)real;
        return (PFN_vkVoidFunction)simulatedAllocateMemory;
    }
    return real;
}

static VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL simulatedGetInstanceProcAddr(VkInstance instance,
                                                                             const char* name) {
    PFN_vkVoidFunction real = realGetInstanceProcAddr(instance, name);
    if (strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr = (PFN_vkGetDeviceProcAddr)real;
        return (PFN_vkVoidFunction)simulatedGetDeviceProcAddr;
    }
    if (strcmp(name, "vkGetPhysicalDeviceFormatProperties") == 0) {
        realGetFormatProperties = (PFN_vkGetPhysicalDeviceFormatProperties)real;
        return (PFN_vkVoidFunction)simulatedFormatProperties;
    }
    return real;
}

int main(int argc, char** argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: lf_c_api_test LIGHT_FIELD_FOLDER COOKED_LFA SCRATCH_FOLDER\n");
        return 2;
    }
    const char* scratch = argv[3];
    EXPECT(lf_abi_version() == LF_ABI_VERSION);

    lf_runner_create_info runnerInfo;
    memset(&runnerInfo, 0, sizeof runnerInfo);
    runnerInfo.size = sizeof runnerInfo;
    runnerInfo.width = SIZE;
    runnerInfo.height = SIZE;
    runnerInfo.device = 2; /* the CPU device: lavapipe */
    runnerInfo.validation = 1;
    runnerInfo.log = onLog;
    lf_runner runner = NULL;
    REQUIRE_OK(lf_runner_create(&runnerInfo, &runner));

    /* The node on the runner's device, as a host creates it on its own. */
    lf_vulkan_handles vulkan;
    memset(&vulkan, 0, sizeof vulkan);
    vulkan.size = sizeof vulkan;
    REQUIRE_OK(lf_runner_vulkan(runner, &vulkan));
    lf_requirements requirements;
    memset(&requirements, 0, sizeof requirements);
    requirements.size = sizeof requirements;
    REQUIRE_OK(lf_get_requirements(&requirements));
    EXPECT(requirements.api_version >= VK_API_VERSION_1_1);
    EXPECT((requirements.queue_flags & VK_QUEUE_GRAPHICS_BIT) != 0);

    lf_node_create_info nodeInfo;
    memset(&nodeInfo, 0, sizeof nodeInfo);
    nodeInfo.size = sizeof nodeInfo;
    nodeInfo.vulkan = &vulkan;
    nodeInfo.log = onLog;
    lf_node node = NULL;
    REQUIRE_OK(lf_node_create(&nodeInfo, &node));

    /* Two-call enumeration of the declared resources. */
    uint32_t count = 0;
    REQUIRE_OK(lf_node_enumerate_resources(node, &count, NULL));
    EXPECT(count == 3);
    lf_resource_desc resources[3];
    memset(resources, 0, sizeof resources);
    for (int i = 0; i < 3; ++i)
        resources[i].size = sizeof(lf_resource_desc);
    uint32_t one = 1;
    EXPECT(lf_node_enumerate_resources(node, &one, resources) == LF_INCOMPLETE && one == 1);
    REQUIRE_OK(lf_node_enumerate_resources(node, &count, resources));
    EXPECT(strcmp(resources[0].name, "colour") == 0 && resources[0].kind == LF_RESOURCE_COLOUR_TARGET);
    EXPECT(resources[0].layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT(strcmp(resources[1].name, "depth") == 0 && resources[1].kind == LF_RESOURCE_DEPTH_TARGET);
    EXPECT(resources[1].layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    EXPECT(resources[2].kind == LF_RESOURCE_CAMERA && resources[2].max_count == 100);

    lf_compile_info compile;
    memset(&compile, 0, sizeof compile);
    compile.size = sizeof compile;
    REQUIRE_OK(lf_runner_compile_info(runner, &compile));
    REQUIRE_OK(lf_node_compile(node, &compile));

    lf_asset_create_info info = assetInfo(argv[1]);
    lf_asset asset = NULL;
    REQUIRE_OK(lf_asset_create(node, &info, &asset));
    lf_asset_info assetDetails;
    memset(&assetDetails, 0, sizeof assetDetails);
    assetDetails.size = sizeof assetDetails;
    REQUIRE_OK(lf_asset_get_info(asset, &assetDetails));
    EXPECT(assetDetails.columns == 3 && assetDetails.rows == 3 && assetDetails.width == SIZE);
    /* RGBA8 views and their RGBA16F half-size pyramid level */
    EXPECT(assetDetails.view_bytes == 9ull * SIZE * SIZE * 4 + 9ull * (SIZE / 2) * (SIZE / 2) * 8);

    lf_instance_create_info instanceInfo;
    memset(&instanceInfo, 0, sizeof instanceInfo);
    instanceInfo.size = sizeof instanceInfo;
    instanceInfo.asset = asset;
    instanceInfo.proxy = LF_PROXY_WINDOW;
    instanceInfo.focus = LF_FOCUS_LIVE;
    lf_instance instance = 0;
    REQUIRE_OK(lf_instance_create(node, &instanceInfo, &instance));
    EXPECT(instance != 0);

    /* A mono frame from the capture camera at the grid centre: the window fills the target. */
    lf_runner_camera cameras[2];
    memset(cameras, 0, sizeof cameras);
    cameras[0].size = cameras[1].size = sizeof(lf_runner_camera);
    REQUIRE_OK(
        lf_asset_capture_camera(asset, 1.0f, 1.0f, 0.05f, 100.0f, 0, cameras[0].view, cameras[0].projection));
    REQUIRE_OK(
        lf_asset_capture_camera(asset, 1.2f, 1.0f, 0.05f, 100.0f, 0, cameras[1].view, cameras[1].projection));
    static unsigned char rgba[SIZE * SIZE * 4];
    static float depth[SIZE * SIZE];
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    const int covered = coveredPixels(rgba, depth, SIZE * SIZE);
    printf("mono frame: %d of %d pixels show the light field\n", covered, SIZE * SIZE);
    EXPECT(covered > SIZE * SIZE * 9 / 10);
    uint64_t instanceBytes = 0;
    REQUIRE_OK(lf_instance_memory(node, instance, &instanceBytes));
    EXPECT(instanceBytes == 2ull * SIZE * SIZE * 4 + (SIZE / 2) * (SIZE / 2) * 4); /* + the pyramid's map */

    /* Depth modes: a backdrop (LF_DEPTH_NONE) shows the same pixels and writes no depth; a caller built
     * against version 1 of the struct (no depth_mode) gets the exact depth. */
    REQUIRE_OK(lf_instance_destroy(node, instance, 0));
    lf_instance_create_info backdropInfo = instanceInfo;
    backdropInfo.depth_mode = LF_DEPTH_NONE;
    REQUIRE_OK(lf_instance_create(node, &backdropInfo, &instance));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    int backdropShown = 0, depthWritten = 0;
    for (int i = 0; i < SIZE * SIZE; ++i) {
        backdropShown += (rgba[i * 4] | rgba[i * 4 + 1] | rgba[i * 4 + 2]) != 0;
        depthWritten += depth[i] < 1.0f;
    }
    printf("backdrop frame: %d pixels shown, %d depths written\n", backdropShown, depthWritten);
    EXPECT(backdropShown > SIZE * SIZE * 9 / 10 && depthWritten == 0);
    REQUIRE_OK(lf_instance_destroy(node, instance, 0));
    lf_instance_create_info versionOne = instanceInfo;
    versionOne.size = (uint32_t)offsetof(lf_instance_create_info, depth_mode);
    versionOne.depth_mode = LF_DEPTH_NONE; /* beyond the size the caller gave: not read */
    REQUIRE_OK(lf_instance_create(node, &versionOne, &instance));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    EXPECT(coveredPixels(rgba, depth, SIZE * SIZE) == covered);

    /* Stereo: two eyes side by side in one execute. */
    REQUIRE_OK(lf_runner_render(runner, node, 2, cameras, rgba, depth));
    const int stereoCovered = coveredPixels(rgba, depth, SIZE * SIZE);
    printf("stereo frame: %d of %d pixels show the light field\n", stereoCovered, SIZE * SIZE);
    EXPECT(stereoCovered > SIZE * SIZE / 2);

    /* Issue 12: the temporal prior keeps the previous frame's maps (from the second frame, camera 0's maps
     * are doubled); only 0 or 1. An asset with the views' level-of-detail chain reports its three extra
     * RGBA16F levels (1/16, 1/64, 1/256 of the texels). */
    uint64_t beforePrior = 0;
    REQUIRE_OK(lf_instance_memory(node, instance, &beforePrior));
    EXPECT_ERROR(lf_instance_set_temporal_prior(node, instance, 2), LF_ERROR_INVALID_VALUE, "enabled 2");
    REQUIRE_OK(lf_instance_set_temporal_prior(node, instance, 1));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    uint64_t withPrior = 0;
    REQUIRE_OK(lf_instance_memory(node, instance, &withPrior));
    /* ... and the list of texels its fallback dispatch scans in full, in both sets of maps (the current and
     * the kept ones swap every frame): a 16-byte header (the indirect arguments and count, temporal_prior.h)
     * and one uint32 per map texel each; and the scan's unfiltered map (a still camera's prior and the value
     * a texel keeps off its scan turn) and its age map, a float per texel each. */
    EXPECT(withPrior == beforePrior + instanceBytes + 2u * (16u + 3u * (uint64_t)SIZE * SIZE * 4));
    /* Its settings: the node's defaults (TemporalSettings), a change round-trips and renders, a value out of
     * range is refused with its field named and the settings stay as they were. */
    lf_temporal_settings temporal;
    memset(&temporal, 0, sizeof temporal);
    temporal.size = sizeof temporal;
    REQUIRE_OK(lf_node_get_temporal(node, &temporal));
    EXPECT(temporal.steps == 2 && temporal.iterations == 3 && temporal.follow_steps == 3 &&
           temporal.cut_distance == 0.25f && temporal.cut_angle == 0.35f && temporal.refresh_period == 8 &&
           temporal.scan_period == 8);
    lf_temporal_settings changedTemporal = temporal;
    changedTemporal.follow_steps = 0;
    changedTemporal.steps = 4;
    changedTemporal.refresh_period = 16;
    changedTemporal.scan_period = 5;
    REQUIRE_OK(lf_node_set_temporal(node, &changedTemporal));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    lf_temporal_settings badTemporal = changedTemporal;
    badTemporal.follow_steps = 17;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE,
                 "followSteps must be 0..16");
    badTemporal = changedTemporal;
    badTemporal.refresh_period = 65;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE,
                 "temporal.refreshPeriod must be 0..64");
    badTemporal = changedTemporal;
    badTemporal.scan_period = 0;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE,
                 "temporal.scanPeriod must be 1..64");
    badTemporal = changedTemporal;
    badTemporal.steps = 0;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE,
                 "temporal.steps must be 1..16");
    badTemporal = changedTemporal;
    badTemporal.iterations = 4000000000u;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE,
                 "lf_temporal_settings.iterations is 4000000000");
    badTemporal = changedTemporal;
    badTemporal.cut_angle = 0.0f;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE, "cutAngle");
    badTemporal = changedTemporal;
    badTemporal.size = 8;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_STRUCT_SIZE,
                 "lf_temporal_settings.size is 8");
    EXPECT_ERROR(lf_node_set_temporal(node, NULL), LF_ERROR_NULL_ARGUMENT,
                 "lf_temporal_settings pointer is NULL");
    EXPECT_ERROR(lf_node_get_temporal(NULL, &temporal), LF_ERROR_INVALID_HANDLE, "node handle is NULL");
    lf_temporal_settings keptTemporal;
    memset(&keptTemporal, 0, sizeof keptTemporal);
    keptTemporal.size = sizeof keptTemporal;
    REQUIRE_OK(lf_node_get_temporal(node, &keptTemporal));
    EXPECT(keptTemporal.follow_steps == 0 && keptTemporal.steps == 4 && keptTemporal.iterations == 3 &&
           keptTemporal.refresh_period == 16 && keptTemporal.scan_period == 5);
    /* A version-1 caller (no refresh_period): its struct is read and written up to history_clamp_margin, and
     * the node keeps its refresh period. */
    lf_temporal_settings temporalVersionOne = changedTemporal;
    temporalVersionOne.size = (uint32_t)offsetof(lf_temporal_settings, refresh_period);
    temporalVersionOne.refresh_period = 0;
    REQUIRE_OK(lf_node_set_temporal(node, &temporalVersionOne));
    memset(&keptTemporal, 0, sizeof keptTemporal);
    keptTemporal.size = (uint32_t)offsetof(lf_temporal_settings, refresh_period);
    keptTemporal.refresh_period = 99u;
    REQUIRE_OK(lf_node_get_temporal(node, &keptTemporal));
    EXPECT(keptTemporal.steps == 4 && keptTemporal.refresh_period == 99u);
    keptTemporal.size = sizeof keptTemporal;
    REQUIRE_OK(lf_node_get_temporal(node, &keptTemporal));
    EXPECT(keptTemporal.refresh_period == 16);
    /* A version-2 caller (no scan_period): the node keeps its scan period. */
    lf_temporal_settings temporalVersionTwo = changedTemporal;
    temporalVersionTwo.size = (uint32_t)offsetof(lf_temporal_settings, scan_period);
    temporalVersionTwo.scan_period = 0;
    REQUIRE_OK(lf_node_set_temporal(node, &temporalVersionTwo));
    keptTemporal.size = sizeof keptTemporal;
    REQUIRE_OK(lf_node_get_temporal(node, &keptTemporal));
    EXPECT(keptTemporal.scan_period == 5 && keptTemporal.refresh_period == 16);
    REQUIRE_OK(lf_node_set_temporal(node, &temporal)); /* back to the defaults */
    EXPECT(temporal.history_current_weight == 0.2f && temporal.history_depth_tolerance == 0.05f &&
           temporal.history_clamp_margin == 0.0f);
    REQUIRE_OK(lf_instance_set_temporal_prior(node, instance, 0));

    /* The colour history: the runner's device enables fragment stores and says so; the instance then keeps
     * two RGBA16F images of the camera's viewport (SIZE x SIZE here), and the frame still renders with the
     * validation layer quiet (checked at the end). */
    EXPECT(vulkan.fragment_stores == 1);
    uint64_t beforeHistory = 0;
    REQUIRE_OK(lf_instance_memory(node, instance, &beforeHistory));
    EXPECT_ERROR(lf_instance_set_colour_history(node, instance, 2), LF_ERROR_INVALID_VALUE, "enabled 2");
    REQUIRE_OK(lf_instance_set_colour_history(node, instance, 1));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    EXPECT(coveredPixels(rgba, depth, SIZE * SIZE) == covered);
    uint64_t withHistory = 0;
    REQUIRE_OK(lf_instance_memory(node, instance, &withHistory));
    EXPECT(withHistory == beforeHistory + 2u * (uint64_t)SIZE * SIZE * 8);
    REQUIRE_OK(lf_instance_set_colour_history(node, instance, 0));
    badTemporal = temporal;
    badTemporal.history_current_weight = 0.0f;
    EXPECT_ERROR(lf_node_set_temporal(node, &badTemporal), LF_ERROR_INVALID_VALUE, "historyCurrentWeight");
    lf_asset_create_info lodInfo = assetInfo(argv[1]);
    lodInfo.level_of_detail = 1;
    lf_asset lodAsset = NULL;
    REQUIRE_OK(lf_asset_create(node, &lodInfo, &lodAsset));
    lf_asset_info lodDetails;
    memset(&lodDetails, 0, sizeof lodDetails);
    lodDetails.size = sizeof lodDetails;
    REQUIRE_OK(lf_asset_get_info(lodAsset, &lodDetails));
    EXPECT(lodDetails.view_bytes ==
           assetDetails.view_bytes + 9ull * 4 *
                                         ((SIZE / 2) * (SIZE / 2) + (SIZE / 4) * (SIZE / 4) +
                                          (SIZE / 8) * (SIZE / 8) + (SIZE / 16) * (SIZE / 16)));
    lf_asset_destroy(lodAsset);

    /* Live focus settings: the renderer's defaults; another pipeline changes the frame; a bad value is
     * refused with its field named and the settings stay as they were. */
    lf_focus_settings focus;
    memset(&focus, 0, sizeof focus);
    focus.size = sizeof focus;
    REQUIRE_OK(lf_node_get_focus(node, &focus));
    EXPECT(focus.scan == LF_FOCUS_SCAN_PYRAMID && focus.edges == LF_FOCUS_EDGES_BLEND &&
           focus.hypotheses == 32);
    EXPECT(focus.method == LF_FOCUS_METHOD_PER_PIXEL && focus.dispersion == LF_FOCUS_METRIC_VARIANCE);
    EXPECT(focus.filter_count == 2 && focus.filters[0] == LF_FOCUS_FILTER_MEDIAN &&
           focus.filters[1] == LF_FOCUS_FILTER_MEDIAN);
    EXPECT(focus.sub_step == 1 && focus.tap_sigma == 0.1f);
    /* From between two views (at a view's own position every focus gives that view). */
    static unsigned char defaultRgba[SIZE * SIZE * 4];
    REQUIRE_OK(lf_runner_render(runner, node, 1, &cameras[1], defaultRgba, depth));
    lf_focus_settings other = focus;
    other.scan = LF_FOCUS_SCAN_BRUTE_FORCE;
    other.dispersion = LF_FOCUS_METRIC_ELEMENT_RANGE;
    other.colour_distance = LF_FOCUS_DISTANCE_LUMA;
    other.filter_count = 2;
    other.filters[0] = LF_FOCUS_FILTER_KUWAHARA;
    other.filters[1] = LF_FOCUS_FILTER_SNN;
    REQUIRE_OK(lf_node_set_focus(node, &other));
    REQUIRE_OK(lf_runner_render(runner, node, 1, &cameras[1], rgba, depth));
    int changed = 0;
    for (int i = 0; i < SIZE * SIZE * 4; ++i)
        changed += rgba[i] != defaultRgba[i];
    printf("another live focus pipeline: %d of %d bytes of the frame changed\n", changed, SIZE * SIZE * 4);
    EXPECT(changed > 0);
    lf_focus_settings bad = other;
    bad.scan = 9;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "lf_focus_settings.scan is 9");
    bad = other;
    bad.filter_count = 9;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "filter_count is 9");
    bad = other;
    bad.method = 2;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "lf_focus_settings.method is 2");
    bad = other;
    bad.hypotheses = 1;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "hypotheses");
    bad = other;
    bad.size = 8;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_STRUCT_SIZE, "lf_focus_settings.size is 8");
    EXPECT_ERROR(lf_node_set_focus(node, NULL), LF_ERROR_NULL_ARGUMENT, "lf_focus_settings pointer is NULL");
    EXPECT_ERROR(lf_node_get_focus(NULL, &focus), LF_ERROR_INVALID_HANDLE, "node handle is NULL");
    lf_focus_settings kept;
    memset(&kept, 0, sizeof kept);
    kept.size = sizeof kept;
    REQUIRE_OK(lf_node_get_focus(node, &kept));
    EXPECT(kept.scan == LF_FOCUS_SCAN_BRUTE_FORCE && kept.filter_count == 2 &&
           kept.filters[1] == LF_FOCUS_FILTER_SNN);
    /* The occlusion-aware, sub-step and guided options round-trip and render; a bad one is refused. */
    lf_focus_settings aware = focus;
    aware.sub_step = 1;
    aware.occlusion_dispersion = 1;
    aware.occlusion_penalty = 2.0f;
    aware.tap_sigma = 0.1f;
    aware.blend_sigma = 0.2f;
    aware.guide_sigma = 0.04f;
    aware.filter_count = 1;
    aware.filters[0] = LF_FOCUS_FILTER_WEIGHTED_MEDIAN;
    aware.resampling = LF_FOCUS_RESAMPLING_CUBIC;
    REQUIRE_OK(lf_node_set_focus(node, &aware));
    REQUIRE_OK(lf_runner_render(runner, node, 1, &cameras[1], rgba, depth));
    memset(&kept, 0, sizeof kept);
    kept.size = sizeof kept;
    REQUIRE_OK(lf_node_get_focus(node, &kept));
    EXPECT(kept.sub_step == 1 && kept.occlusion_dispersion == 1 && kept.occlusion_penalty == 2.0f &&
           kept.tap_sigma == 0.1f && kept.blend_sigma == 0.2f && kept.guide_sigma == 0.04f &&
           kept.filters[0] == LF_FOCUS_FILTER_WEIGHTED_MEDIAN &&
           kept.resampling == LF_FOCUS_RESAMPLING_CUBIC);
    EXPECT(focus.resampling == LF_FOCUS_RESAMPLING_BILINEAR); /* the node's default */
    bad = aware;
    bad.resampling = 2;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "lf_focus_settings.resampling is 2");
    bad = aware;
    bad.occlusion_penalty = 0.5f;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "occlusion penalty");
    bad = aware;
    bad.sub_step = 2;
    EXPECT_ERROR(lf_node_set_focus(node, &bad), LF_ERROR_INVALID_VALUE, "lf_focus_settings.sub_step is 2");
    REQUIRE_OK(lf_node_set_focus(node, &focus)); /* back to the defaults */

    /* The cooked .lfa: views decoded through its view cache, the stored per-cell focus maps drive a
     * precomputed instance (no maps computed here), streaming 4 of the 9 views. */
    lf_asset_create_info lfaInfo = assetInfo(argv[2]);
    lfaInfo.resident_views = 4;
    lf_asset lfaAsset = NULL;
    REQUIRE_OK(lf_asset_create(node, &lfaInfo, &lfaAsset));
    lf_asset_info lfaDetails;
    memset(&lfaDetails, 0, sizeof lfaDetails);
    lfaDetails.size = sizeof lfaDetails;
    REQUIRE_OK(lf_asset_get_info(lfaAsset, &lfaDetails));
    /* four cells' maps at the cook's default resolution, a quarter of the view's, as float32 on the device */
    EXPECT(lfaDetails.columns == 3 && lfaDetails.cell_map_bytes == 4ull * (SIZE / 4) * (SIZE / 4) * 4);
    EXPECT(lfaDetails.view_bytes == 4ull * SIZE * SIZE * 4 + 4ull * (SIZE / 2) * (SIZE / 2) * 8);
    lf_instance_create_info lfaInstanceInfo = instanceInfo;
    lfaInstanceInfo.asset = lfaAsset;
    lfaInstanceInfo.focus = LF_FOCUS_PRECOMPUTED;
    lf_instance lfaInstance = 0;
    REQUIRE_OK(lf_instance_destroy(node, instance, 0)); /* draw the .lfa instance alone */
    REQUIRE_OK(lf_instance_create(node, &lfaInstanceInfo, &lfaInstance));
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    const int lfaCovered = coveredPixels(rgba, depth, SIZE * SIZE);
    printf(".lfa frame (precomputed focus, streamed views): %d of %d pixels\n", lfaCovered, SIZE * SIZE);
    EXPECT(lfaCovered > SIZE * SIZE * 9 / 10);
    REQUIRE_OK(lf_instance_destroy(node, lfaInstance, 0));
    lf_asset_destroy(lfaAsset);
    REQUIRE_OK(lf_instance_create(node, &instanceInfo, &instance));

    /* Misuse: each call fails with its code and a message. */
    lf_node badNode = NULL;
    EXPECT_ERROR(lf_node_create(NULL, &badNode), LF_ERROR_NULL_ARGUMENT, "NULL");
    lf_node_create_info shortInfo = nodeInfo;
    shortInfo.size = 4;
    EXPECT_ERROR(lf_node_create(&shortInfo, &badNode), LF_ERROR_STRUCT_SIZE, "lf_node_create_info.size is 4");
    EXPECT(badNode == NULL);
    lf_compile_info badCompile = compile;
    badCompile.size = 0;
    EXPECT_ERROR(lf_node_compile(node, &badCompile), LF_ERROR_STRUCT_SIZE, "lf_compile_info.size");
    badCompile.size = 1u << 20;
    EXPECT_ERROR(lf_node_compile(node, &badCompile), LF_ERROR_STRUCT_SIZE, "lf_compile_info.size");
    badCompile = compile;
    badCompile.depth_format = VK_FORMAT_R8G8B8A8_UNORM;
    EXPECT_ERROR(lf_node_compile(node, &badCompile), LF_ERROR_INVALID_VALUE, "not a depth format");
    REQUIRE_OK(lf_node_compile(node, &compile)); /* the node still works after a rejected compile */

    lf_execute_info execute;
    memset(&execute, 0, sizeof execute);
    execute.size = sizeof execute;
    EXPECT_ERROR(lf_node_execute(NULL, &execute), LF_ERROR_INVALID_HANDLE, "node handle is NULL");
    EXPECT_ERROR(lf_node_execute(node, NULL), LF_ERROR_NULL_ARGUMENT, "lf_execute_info");
    EXPECT_ERROR(lf_node_execute(node, &execute), LF_ERROR_NULL_ARGUMENT, "command_buffer");
    lf_view view;
    memset(&view, 0, sizeof view);
    view.size = sizeof view;
    view.width = view.height = SIZE;
    execute.command_buffer = (VkCommandBuffer)(uintptr_t)0x1; /* never recorded into: the checks come first */
    EXPECT_ERROR(lf_node_execute(node, &execute), LF_ERROR_MISSING_RESOURCE, "no camera");
    execute.view_count = 1;
    execute.views = &view;
    EXPECT_ERROR(lf_node_execute(node, &execute), LF_ERROR_MISSING_RESOURCE, "no colour target");
    view.size = 2;
    EXPECT_ERROR(lf_node_execute(node, &execute), LF_ERROR_STRUCT_SIZE, "lf_view.size is 2");

    EXPECT_ERROR(lf_asset_get_info(NULL, &assetDetails), LF_ERROR_INVALID_HANDLE, "asset handle is NULL");
    lf_instance_create_info badInstance = instanceInfo;
    badInstance.asset = NULL;
    lf_instance badId = 0;
    EXPECT_ERROR(lf_instance_create(node, &badInstance, &badId), LF_ERROR_INVALID_HANDLE,
                 "asset handle is NULL");
    badInstance = instanceInfo;
    badInstance.focus = LF_FOCUS_PRECOMPUTED;
    EXPECT_ERROR(lf_instance_create(node, &badInstance, &badId), LF_ERROR_INVALID_VALUE, "cell focus maps");
    badInstance.focus = (lf_focus_mode)7;
    EXPECT_ERROR(lf_instance_create(node, &badInstance, &badId), LF_ERROR_INVALID_VALUE, "focus mode 7");
    badInstance = instanceInfo;
    badInstance.depth_mode = 3;
    EXPECT_ERROR(lf_instance_create(node, &badInstance, &badId), LF_ERROR_INVALID_VALUE, "depth_mode 3");
    const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_ERROR(lf_instance_set_transform(node, 999, identity), LF_ERROR_INVALID_VALUE, "no instance 999");
    EXPECT_ERROR(lf_runner_render(runner, node, 3, cameras, NULL, NULL), LF_ERROR_INVALID_VALUE,
                 "camera_count 3");
    EXPECT_ERROR(lf_runner_render(NULL, node, 1, cameras, NULL, NULL), LF_ERROR_INVALID_HANDLE,
                 "runner handle");

    /* The views' own disparity (docs/node.md "Per-view disparity"): the node's tolerance is version 2 of
     * lf_node_create_info. Out of range is refused naming the field; a version-1 caller gets the default
     * (on: the asset holds every view's map, R16F); 0 turns it off: the asset holds only the 2-byte
     * placeholder, and its frame is the frame of the same views without depth, byte for byte. */
    char depthFolder[4096];
    snprintf(depthFolder, sizeof depthFolder, "%s/c-api-depth", scratch);
    EXPECT(folderWithDepth(argv[1], depthFolder, 2.5f));
    lf_node_create_info toleranceInfo = nodeInfo;
    toleranceInfo.has_view_disparity_tolerance = 1;
    toleranceInfo.view_disparity_tolerance = 8.5f;
    lf_node refusedNode = NULL;
    EXPECT_ERROR(lf_node_create(&toleranceInfo, &refusedNode), LF_ERROR_INVALID_VALUE,
                 "lf_node_create_info.view_disparity_tolerance must be in [0, 8] hypothesis steps, got 8.5");
    toleranceInfo.view_disparity_tolerance = -1.0f;
    EXPECT_ERROR(lf_node_create(&toleranceInfo, &refusedNode), LF_ERROR_INVALID_VALUE,
                 "view_disparity_tolerance");
    EXPECT(refusedNode == NULL);
    lf_asset_create_info depthInfo = assetInfo(depthFolder);
    lf_asset depthAsset = NULL;
    REQUIRE_OK(lf_asset_create(node, &depthInfo, &depthAsset)); /* the first node: version 2, the default */
    lf_asset_info depthDetails;
    memset(&depthDetails, 0, sizeof depthDetails);
    depthDetails.size = sizeof depthDetails;
    REQUIRE_OK(lf_asset_get_info(depthAsset, &depthDetails));
    EXPECT(depthDetails.view_disparity_bytes == 9ull * SIZE * SIZE * 2);
    EXPECT(assetDetails.view_disparity_bytes == 2); /* the first asset has no depth: the placeholder */
    lf_asset_info versionOneDetails;
    memset(&versionOneDetails, 0, sizeof versionOneDetails);
    versionOneDetails.size = (uint32_t)offsetof(lf_asset_info, view_disparity_bytes);
    versionOneDetails.view_disparity_bytes = 77; /* beyond the size the caller gave: not written */
    REQUIRE_OK(lf_asset_get_info(depthAsset, &versionOneDetails));
    EXPECT(versionOneDetails.view_disparity_bytes == 77 &&
           versionOneDetails.view_bytes == depthDetails.view_bytes);
    lf_asset_destroy(depthAsset);
    lf_node_create_info versionOneNode = nodeInfo;
    versionOneNode.size = (uint32_t)offsetof(lf_node_create_info, has_view_disparity_tolerance);
    versionOneNode.has_view_disparity_tolerance = 1; /* beyond the size the caller gave: not read */
    versionOneNode.view_disparity_tolerance = 0.0f;
    lf_node defaultNode = NULL;
    REQUIRE_OK(lf_node_create(&versionOneNode, &defaultNode));
    REQUIRE_OK(lf_asset_create(defaultNode, &depthInfo, &depthAsset));
    REQUIRE_OK(lf_asset_get_info(depthAsset, &depthDetails));
    EXPECT(depthDetails.view_disparity_bytes == 9ull * SIZE * SIZE * 2);
    lf_asset_destroy(depthAsset);
    lf_node_destroy(defaultNode);
    toleranceInfo.view_disparity_tolerance = 0.0f;
    lf_node offNode = NULL;
    REQUIRE_OK(lf_node_create(&toleranceInfo, &offNode));
    REQUIRE_OK(lf_node_compile(offNode, &compile));
    REQUIRE_OK(lf_asset_create(offNode, &depthInfo, &depthAsset));
    REQUIRE_OK(lf_asset_get_info(depthAsset, &depthDetails));
    EXPECT(depthDetails.view_disparity_bytes == 2);
    lf_asset_create_info plainInfo = assetInfo(argv[1]);
    lf_asset plainAsset = NULL;
    REQUIRE_OK(lf_asset_create(offNode, &plainInfo, &plainAsset));
    static unsigned char plainRgba[SIZE * SIZE * 4], depthRgba[SIZE * SIZE * 4];
    static float plainDepth[SIZE * SIZE], depthDepth[SIZE * SIZE];
    lf_instance_create_info offInstanceInfo = instanceInfo;
    lf_instance offInstance = 0;
    offInstanceInfo.asset = plainAsset;
    REQUIRE_OK(lf_instance_create(offNode, &offInstanceInfo, &offInstance));
    REQUIRE_OK(lf_runner_render(runner, offNode, 1, cameras, plainRgba, plainDepth));
    REQUIRE_OK(lf_instance_destroy(offNode, offInstance, 0));
    offInstanceInfo.asset = depthAsset;
    REQUIRE_OK(lf_instance_create(offNode, &offInstanceInfo, &offInstance));
    REQUIRE_OK(lf_runner_render(runner, offNode, 1, cameras, depthRgba, depthDepth));
    REQUIRE_OK(lf_instance_destroy(offNode, offInstance, 0));
    EXPECT(coveredPixels(depthRgba, depthDepth, SIZE * SIZE) > SIZE * SIZE * 9 / 10);
    EXPECT(memcmp(plainRgba, depthRgba, sizeof plainRgba) == 0);
    EXPECT(memcmp(plainDepth, depthDepth, sizeof plainDepth) == 0);
    lf_asset_destroy(depthAsset);
    lf_asset_destroy(plainAsset);
    lf_node_destroy(offNode);

    /* Assets that cannot be read. */
    char path[4096];
    lf_asset badAsset = NULL;
    snprintf(path, sizeof path, "%s/c-api-missing-folder", scratch);
    info = assetInfo(path);
    EXPECT_ERROR(lf_asset_create(node, &info, &badAsset), LF_ERROR_ASSET, "c-api-missing-folder");
    snprintf(path, sizeof path, "%s/c-api-corrupt", scratch);
    mkdir(path, 0755);
    char file[4200];
    snprintf(file, sizeof file, "%s/lightfield.json", path);
    writeFile(file, "{ \"grid\": [3, oops");
    snprintf(file, sizeof file, "%s/view_00_00.png", path);
    writeFile(file, "not a PNG");
    info = assetInfo(path);
    EXPECT_ERROR(lf_asset_create(node, &info, &badAsset), LF_ERROR_ASSET, "c-api-corrupt");
    snprintf(path, sizeof path, "%s/c-api-corrupt.lfa", scratch);
    writeFile(path, "LFA? truncated");
    info = assetInfo(path);
    EXPECT_ERROR(lf_asset_create(node, &info, &badAsset), LF_ERROR_ASSET, "c-api-corrupt.lfa");
    /* The .lfa magic, then nothing a header needs: the reader names the file and what is missing. */
    snprintf(path, sizeof path, "%s/c-api-truncated.lfa", scratch);
    writeFile(path, "\x89LFA\r\n\x1a\n\x01");
    info = assetInfo(path);
    EXPECT_ERROR(lf_asset_create(node, &info, &badAsset), LF_ERROR_ASSET, "c-api-truncated.lfa");
    info = assetInfo(argv[1]);
    info.size = 8;
    EXPECT_ERROR(lf_asset_create(node, &info, &badAsset), LF_ERROR_STRUCT_SIZE,
                 "lf_asset_create_info.size is 8");
    EXPECT(badAsset == NULL);
    EXPECT(errorsLogged > 10); /* the errors with a handle went to its log callback too */

    /* The codes the library's error categories give, each produced through the ABI: a second node on the
     * same device whose dispatch table simulates the device's failures (see simulatedGetInstanceProcAddr). */
    lf_vulkan_handles simulatedVulkan = vulkan;
    simulatedVulkan.size = (uint32_t)offsetof(lf_vulkan_handles, fragment_stores); /* version 1 */
    simulatedVulkan.fragment_stores = 1; /* beyond the size the caller gave: not read */
    realGetInstanceProcAddr = vulkan.get_instance_proc_addr;
    simulatedVulkan.get_instance_proc_addr = simulatedGetInstanceProcAddr;
    lf_node_create_info simulatedInfo = nodeInfo;
    simulatedInfo.vulkan = &simulatedVulkan;
    lf_node simulated = NULL;
    REQUIRE_OK(lf_node_create(&simulatedInfo, &simulated));
    lf_execute_info early;
    memset(&early, 0, sizeof early);
    early.size = sizeof early;
    EXPECT_ERROR(lf_node_execute(simulated, &early), LF_ERROR_NOT_COMPILED, "not compiled");
    simulatedPipelineResult = VK_ERROR_DEVICE_LOST;
    EXPECT_ERROR(lf_node_compile(simulated, &compile), LF_ERROR_DEVICE, "VK_ERROR_DEVICE_LOST");
    simulatedPipelineResult = VK_ERROR_VALIDATION_FAILED_EXT; /* no correct call gets it: a library bug */
    EXPECT_ERROR(lf_node_compile(simulated, &compile), LF_ERROR_INTERNAL, "VK_ERROR_VALIDATION_FAILED_EXT");
    simulatedPipelineResult = VK_SUCCESS;
    simulatedUnsupported = VK_FORMAT_B8G8R8A8_UNORM;
    lf_compile_info unblendable = compile;
    unblendable.colour_format = VK_FORMAT_B8G8R8A8_UNORM;
    EXPECT_ERROR(lf_node_compile(simulated, &unblendable), LF_ERROR_UNSUPPORTED, "cannot be blended into");
    simulatedUnsupported = VK_FORMAT_UNDEFINED;
    REQUIRE_OK(lf_node_compile(simulated, &compile)); /* a failed compile leaves the node usable */
    info = assetInfo(argv[1]);
    simulateOutOfMemory = 1;
    EXPECT_ERROR(lf_asset_create(simulated, &info, &badAsset), LF_ERROR_OUT_OF_MEMORY,
                 "VK_ERROR_OUT_OF_DEVICE_MEMORY");
    simulateOutOfMemory = 0;
    EXPECT(badAsset == NULL);
    lf_asset simulatedAsset = NULL;
    REQUIRE_OK(lf_asset_create(simulated, &info, &simulatedAsset));
    lf_instance_create_info simulatedInstanceInfo = instanceInfo;
    simulatedInstanceInfo.asset = simulatedAsset;
    lf_instance simulatedInstance = 0;
    REQUIRE_OK(lf_instance_create(simulated, &simulatedInstanceInfo, &simulatedInstance));
    /* Its handles are version 1 (no fragment_stores): the colour history is refused, naming the feature. */
    EXPECT_ERROR(lf_instance_set_colour_history(simulated, simulatedInstance, 1), LF_ERROR_UNSUPPORTED,
                 "fragmentStoresAndAtomics");
    REQUIRE_OK(lf_runner_render(runner, simulated, 1, cameras, rgba, depth));
    EXPECT(coveredPixels(rgba, depth, SIZE * SIZE) == covered); /* the same frame as the first node's */
    REQUIRE_OK(lf_instance_destroy(simulated, simulatedInstance, 0));
    lf_asset_destroy(simulatedAsset);
    lf_node_destroy(simulated);

    /* Frames still render after all that, with the validation layer quiet. */
    REQUIRE_OK(lf_runner_render(runner, node, 1, cameras, rgba, depth));
    EXPECT(coveredPixels(rgba, depth, SIZE * SIZE) == covered);
    uint32_t messages = 0;
    REQUIRE_OK(lf_runner_validation_messages(runner, &messages));
    EXPECT(messages == 0);

    /* Destroying the node first orphans its assets: calls on them then fail cleanly. */
    lf_asset orphan = NULL;
    info = assetInfo(argv[1]);
    REQUIRE_OK(lf_asset_create(node, &info, &orphan));
    REQUIRE_OK(lf_instance_destroy(node, instance, 0));
    lf_asset_destroy(asset);
    lf_node_destroy(node);
    EXPECT_ERROR(lf_asset_get_info(orphan, &assetDetails), LF_ERROR_INVALID_HANDLE, "node was destroyed");
    lf_asset_destroy(orphan);
    lf_node_destroy(NULL);
    lf_asset_destroy(NULL);
    lf_runner_destroy(runner);
    lf_runner_destroy(NULL);

    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    printf("C ABI: all checks passed\n");
    return 0;
}
