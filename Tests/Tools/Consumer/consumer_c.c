/* The installed C ABI on a cooked asset: a hostless runner on the CPU device, a node created on its device,
 * the .lfa as an asset, a window instance in precomputed focus mode, one frame read back. Usage:
 * consumer_c ASSET.lfa. Exits non-zero when a call fails, the frame does not show the light field, or the
 * device reported a validation message. */
#include <lightfield/lightfield.h>

#include <stdio.h>
#include <string.h>

#define SIZE 64

#define CHECK(call)                                                                                          \
    do {                                                                                                     \
        lf_result result_ = (call);                                                                          \
        if (result_ != LF_SUCCESS) {                                                                         \
            fprintf(stderr, "consumer_c: %s gave %s: %s\n", #call, lf_result_name(result_),                  \
                    lf_last_error_message());                                                                \
            return 1;                                                                                        \
        }                                                                                                    \
    } while (0)

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: consumer_c ASSET.lfa\n");
        return 2;
    }
    lf_runner_create_info runnerInfo;
    memset(&runnerInfo, 0, sizeof runnerInfo);
    runnerInfo.size = sizeof runnerInfo;
    runnerInfo.width = SIZE;
    runnerInfo.height = SIZE;
    runnerInfo.device = 2; /* the CPU device */
    runnerInfo.validation = 1;
    lf_runner runner = NULL;
    CHECK(lf_runner_create(&runnerInfo, &runner));

    lf_vulkan_handles vulkan;
    memset(&vulkan, 0, sizeof vulkan);
    vulkan.size = sizeof vulkan;
    CHECK(lf_runner_vulkan(runner, &vulkan));
    lf_node_create_info nodeInfo;
    memset(&nodeInfo, 0, sizeof nodeInfo);
    nodeInfo.size = sizeof nodeInfo;
    nodeInfo.vulkan = &vulkan;
    lf_node node = NULL;
    CHECK(lf_node_create(&nodeInfo, &node));
    lf_compile_info compile;
    memset(&compile, 0, sizeof compile);
    compile.size = sizeof compile;
    CHECK(lf_runner_compile_info(runner, &compile));
    CHECK(lf_node_compile(node, &compile));

    lf_asset_create_info assetInfo;
    memset(&assetInfo, 0, sizeof assetInfo);
    assetInfo.size = sizeof assetInfo;
    assetInfo.path = argv[1];
    /* A synthetic grid has no camera: give it one the node can place (d + d0 > 0 over its range). */
    assetInfo.fov_x = 0.8f;
    assetInfo.spacing_x = 0.1f;
    assetInfo.spacing_y = 0.1f;
    assetInfo.d0 = 3.0f;
    assetInfo.has_d0 = 1;
    lf_asset asset = NULL;
    CHECK(lf_asset_create(node, &assetInfo, &asset));
    lf_asset_info details;
    memset(&details, 0, sizeof details);
    details.size = sizeof details;
    CHECK(lf_asset_get_info(asset, &details));

    lf_instance_create_info instanceInfo;
    memset(&instanceInfo, 0, sizeof instanceInfo);
    instanceInfo.size = sizeof instanceInfo;
    instanceInfo.asset = asset;
    instanceInfo.proxy = LF_PROXY_WINDOW;
    instanceInfo.focus = LF_FOCUS_PRECOMPUTED;
    lf_instance instance = 0;
    CHECK(lf_instance_create(node, &instanceInfo, &instance));

    lf_runner_camera camera;
    memset(&camera, 0, sizeof camera);
    camera.size = sizeof camera;
    CHECK(lf_asset_capture_camera(asset, 1.5f, 1.5f, 0.05f, 50.0f, 0, camera.view, camera.projection));
    static unsigned char rgba[SIZE * SIZE * 4];
    static float depth[SIZE * SIZE];
    CHECK(lf_runner_render(runner, node, 1, &camera, rgba, depth));
    int covered = 0;
    for (int i = 0; i < SIZE * SIZE; ++i)
        if ((rgba[i * 4] | rgba[i * 4 + 1] | rgba[i * 4 + 2]) != 0 && depth[i] < 1.0f)
            ++covered;
    uint32_t messages = 0;
    CHECK(lf_runner_validation_messages(runner, &messages));
    printf("consumer (C ABI %u): %u x %u asset, frame from 1.5,1.5: %d of %d pixels show the light field, "
           "%u validation messages\n",
           lf_abi_version(), details.columns, details.rows, covered, SIZE * SIZE, messages);

    lf_instance_destroy(node, instance, 0);
    lf_asset_destroy(asset);
    lf_node_destroy(node);
    lf_runner_destroy(runner);
    return covered > SIZE * SIZE * 9 / 10 && messages == 0 ? 0 : 1;
}
