/* Session 9 (api): what an asset's creation costs with the node's per-view focus on (the default) and off
 * (lf_node_create_info.view_disparity_tolerance 0), through the C ABI on the hostless runner's CPU device:
 * wall time of lf_asset_create (median of the repeats, the two taking turns) and the view-disparity bytes.
 * Build and run (docs/benchmarks.md, issue 11, "Session 9 (api)"):
 *   cc -O2 -I Plugin/include docs/bench/issue11/s9-asset-startup.c -L build/Plugin -llightfield \
 *      -Wl,-rpath,$PWD/build/Plugin -o /tmp/s9-asset-startup && /tmp/s9-asset-startup ASSET [REPEATS] */
#include "lightfield/lightfield.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int byValue(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

int main(int argc, char** argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: s9-asset-startup ASSET [REPEATS]\n");
        return 2;
    }
    const int repeats = argc > 2 ? atoi(argv[2]) : 5;
    if (repeats < 1 || repeats > 64)
        return 2;
    lf_runner_create_info runnerInfo;
    memset(&runnerInfo, 0, sizeof runnerInfo);
    runnerInfo.size = sizeof runnerInfo;
    runnerInfo.width = runnerInfo.height = 64;
    runnerInfo.device = 2;
    lf_runner runner = NULL;
    lf_vulkan_handles vulkan;
    memset(&vulkan, 0, sizeof vulkan);
    vulkan.size = sizeof vulkan;
    if (lf_runner_create(&runnerInfo, &runner) != LF_SUCCESS ||
        lf_runner_vulkan(runner, &vulkan) != LF_SUCCESS) {
        fprintf(stderr, "runner: %s\n", lf_last_error_message());
        return 1;
    }
    lf_node nodes[2] = {NULL, NULL};
    for (int on = 0; on < 2; ++on) {
        lf_node_create_info info;
        memset(&info, 0, sizeof info);
        info.size = sizeof info;
        info.vulkan = &vulkan;
        info.has_view_disparity_tolerance = on ? 0u : 1u; /* on: the default */
        info.view_disparity_tolerance = 0.0f;
        if (lf_node_create(&info, &nodes[on]) != LF_SUCCESS) {
            fprintf(stderr, "node: %s\n", lf_last_error_message());
            return 1;
        }
    }
    double ms[2][64];
    uint64_t bytes[2] = {0, 0}, total[2] = {0, 0};
    for (int i = 0; i < repeats; ++i)
        for (int on = 0; on < 2; ++on) {
            lf_asset_create_info info;
            memset(&info, 0, sizeof info);
            info.size = sizeof info;
            info.path = argv[1];
            lf_asset asset = NULL;
            const double start = now();
            if (lf_asset_create(nodes[on], &info, &asset) != LF_SUCCESS) {
                fprintf(stderr, "asset: %s\n", lf_last_error_message());
                return 1;
            }
            ms[on][i] = 1e3 * (now() - start);
            lf_asset_info details;
            memset(&details, 0, sizeof details);
            details.size = sizeof details;
            lf_asset_get_info(asset, &details);
            bytes[on] = details.view_disparity_bytes;
            total[on] = details.view_bytes + details.cell_map_bytes + details.view_disparity_bytes;
            lf_asset_destroy(asset);
        }
    for (int on = 1; on >= 0; --on) {
        qsort(ms[on], (size_t)repeats, sizeof(double), byValue);
        printf("%s: lf_asset_create median %.1f ms (min %.1f, max %.1f, %d repeats); view disparity %llu B, "
               "asset %llu B\n",
               on ? "tolerance 0.5 (default)" : "tolerance 0 (off)   ", ms[on][repeats / 2], ms[on][0],
               ms[on][repeats - 1], repeats, (unsigned long long)bytes[on], (unsigned long long)total[on]);
    }
    lf_node_destroy(nodes[0]);
    lf_node_destroy(nodes[1]);
    lf_runner_destroy(runner);
    return 0;
}
