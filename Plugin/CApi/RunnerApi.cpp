// The C ABI of the hostless runner (lightfield.h): a device and targets of its own, driving a node made
// through lf_node_create on that device like any host's.
#include "CApi/Handles.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

using namespace lf;
using namespace lf::capi;

namespace {

Log logOf(lf_runner runner) {
    return runner && runner->magic == kRunnerMagic ? runner->log : Log{};
}

std::uint8_t toByte(float value) {
    return std::uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

} // namespace

extern "C" {

lf_result lf_runner_create(const lf_runner_create_info* info, lf_runner* out) {
    const Log log = info ? Log{info->log, info->log_user_data} : Log{};
    return guarded(log, "lf_runner_create", [&] {
        requireStruct(info, "lf_runner_create_info");
        if (!out)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "the output handle pointer is NULL"};
        *out = nullptr;
        if (info->device > 2)
            fail(Errc::InvalidArgument, "device " + std::to_string(info->device) + " (0 auto, 1 GPU, 2 CPU)");
        if (info->width == 0 || info->height == 0 || info->width > 8192 || info->height > 8192)
            fail(Errc::InvalidArgument, "target size " + std::to_string(info->width) + " x " +
                                            std::to_string(info->height) + " (1..8192 each)");
        node::RunnerOptions options;
        options.width = info->width;
        options.height = info->height;
        options.depth = info->reverse_z ? node::DepthConvention::Reverse : node::DepthConvention::Standard;
        options.context.device = info->device == 1   ? gpu::DevicePreference::Gpu
                                 : info->device == 2 ? gpu::DevicePreference::Cpu
                                                     : gpu::DevicePreference::Auto;
        options.context.validation = info->validation != 0;
        options.context.log = forwardLog(log);
        auto handle = std::make_unique<lf_runner_T>();
        handle->log = log;
        handle->runner = std::make_unique<node::HostlessRunner>(options);
        *out = handle.release();
        return LF_SUCCESS;
    });
}

void lf_runner_destroy(lf_runner runner) {
    if (!runner || runner->magic != kRunnerMagic)
        return;
    runner->magic = 0;
    delete runner;
}

lf_result lf_runner_vulkan(lf_runner runner, lf_vulkan_handles* handles) {
    return guarded(logOf(runner), "lf_runner_vulkan", [&] {
        lf_runner_T& r = requireRunner(runner);
        requireStruct(handles, "lf_vulkan_handles", offsetof(lf_vulkan_handles, fragment_stores));
        const gpu::HostVulkan host = r.runner->hostVulkan();
        handles->instance = host.instance;
        handles->physical_device = host.physicalDevice;
        handles->device = host.device;
        handles->queue_family = host.queueFamily;
        handles->queue = host.queue;
        handles->get_instance_proc_addr = host.getInstanceProcAddr;
        handles->api_version = host.apiVersion;
        handles->debug_utils = host.debugUtils ? 1u : 0u;
        if (holdsMember(handles->size, offsetof(lf_vulkan_handles, fragment_stores),
                        sizeof(handles->fragment_stores)))
            handles->fragment_stores = host.enabledFeatures.fragmentStoresAndAtomics ? 1u : 0u;
        return LF_SUCCESS;
    });
}

lf_result lf_runner_compile_info(lf_runner runner, lf_compile_info* info) {
    return guarded(logOf(runner), "lf_runner_compile_info", [&] {
        lf_runner_T& r = requireRunner(runner);
        requireStruct(info, "lf_compile_info");
        const node::CompileDesc desc = r.runner->compileDesc();
        info->colour_format = desc.colourFormat;
        info->depth_format = desc.depthFormat;
        info->reverse_z = desc.depth == node::DepthConvention::Reverse ? 1u : 0u;
        return LF_SUCCESS;
    });
}

lf_result lf_runner_render(lf_runner runner, lf_node node, uint32_t camera_count,
                           const lf_runner_camera* cameras, uint8_t* rgba, float* depth) {
    return guarded(logOf(runner), "lf_runner_render", [&] {
        lf_runner_T& r = requireRunner(runner);
        lf_node_T& n = requireNode(node);
        if (camera_count == 0 || !cameras)
            throw AbiError{LF_ERROR_MISSING_RESOURCE, "no camera (camera_count 0 or cameras NULL)"};
        if (camera_count > 2)
            fail(Errc::InvalidArgument, "camera_count " + std::to_string(camera_count) + " (1 or 2)");
        if (!n.node->compiled())
            throw AbiError{LF_ERROR_NOT_COMPILED, "the node is not compiled (lf_node_compile first)"};
        const std::uint32_t width = r.runner->options().width;
        const std::uint32_t height = r.runner->options().height;
        std::vector<node::RunnerView> views;
        for (std::uint32_t i = 0; i < camera_count; ++i) {
            requireSize(cameras[i].size, sizeof(lf_runner_camera), "lf_runner_camera");
            node::RunnerView view;
            view.camera.view = matrixFrom(cameras[i].view);
            view.camera.projection = matrixFrom(cameras[i].projection);
            if (camera_count == 2) // side by side, like a headset's eyes in one target
                view.viewport = {{std::int32_t(i * (width / 2)), 0}, {width / 2, height}};
            views.push_back(view);
        }
        const node::RunnerFrame frame = r.runner->render(*n.node, views);
        if (rgba)
            for (std::size_t i = 0; i < frame.colour.data.size(); ++i)
                rgba[i] = toByte(frame.colour.data[i]);
        if (depth)
            std::copy(frame.depth.data.begin(), frame.depth.data.end(), depth);
        return LF_SUCCESS;
    });
}

lf_result lf_runner_validation_messages(lf_runner runner, uint32_t* count) {
    return guarded(logOf(runner), "lf_runner_validation_messages", [&] {
        lf_runner_T& r = requireRunner(runner);
        if (!count)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "count is NULL"};
        *count = r.runner->context().validationErrorCount() + r.runner->context().validationWarningCount();
        return LF_SUCCESS;
    });
}

} // extern "C"
