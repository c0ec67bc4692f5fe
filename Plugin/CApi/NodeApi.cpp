// The C ABI of the node: creation, reflection, compilation, execution (lightfield.h).
#include "CApi/Handles.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

using namespace lf;
using namespace lf::capi;

namespace {

const Log kNoLog{};

lf_resource_kind kindOf(node::ResourceKind kind) {
    switch (kind) {
    case node::ResourceKind::ColourTarget:
        return LF_RESOURCE_COLOUR_TARGET;
    case node::ResourceKind::DepthTarget:
        return LF_RESOURCE_DEPTH_TARGET;
    case node::ResourceKind::CameraData:
        return LF_RESOURCE_CAMERA;
    }
    return LF_RESOURCE_CAMERA;
}

lf_resource_access accessOf(node::ResourceAccess access) {
    switch (access) {
    case node::ResourceAccess::Read:
        return LF_ACCESS_READ;
    case node::ResourceAccess::Write:
        return LF_ACCESS_WRITE;
    case node::ResourceAccess::ReadWrite:
        return LF_ACCESS_READ_WRITE;
    }
    return LF_ACCESS_READ;
}

node::ViewTarget viewTarget(const lf_view& view, std::uint32_t index) {
    requireSize(view.size, sizeof(lf_view), "lf_view");
    if (view.colour == VK_NULL_HANDLE || view.depth == VK_NULL_HANDLE)
        throw AbiError{LF_ERROR_MISSING_RESOURCE, "view " + std::to_string(index) + " has no " +
                                                      (view.colour == VK_NULL_HANDLE ? "colour" : "depth") +
                                                      " target (declared by the node)"};
    node::ViewTarget target;
    target.camera.view = matrixFrom(view.view);
    target.camera.projection = matrixFrom(view.projection);
    target.colour = view.colour;
    target.depth = view.depth;
    target.extent = {view.width, view.height};
    target.viewport = {{view.viewport_x, view.viewport_y}, {view.viewport_width, view.viewport_height}};
    return target;
}

// Checked here, not only by the node, so the message names the C field a host set.
float viewDisparityTolerance(float value) {
    if (!(value >= 0.0f && value <= 8.0f))
        throw AbiError{
            LF_ERROR_INVALID_VALUE,
            concat("lf_node_create_info.view_disparity_tolerance must be in [0, 8] hypothesis steps, got ",
                   value)};
    return value;
}

} // namespace

extern "C" {

lf_result lf_get_requirements(lf_requirements* requirements) {
    return guarded(kNoLog, "lf_get_requirements", [&] {
        requireStruct(requirements, "lf_requirements");
        const node::NodeRequirements r = node::LightFieldNode::requirements();
        requirements->api_version = r.apiVersion;
        requirements->queue_flags = r.queueFlags;
        requirements->device_extension_count = std::uint32_t(r.deviceExtensions.size());
        return LF_SUCCESS;
    });
}

lf_result lf_enumerate_device_extensions(uint32_t* count, const char** names) {
    return guarded(kNoLog, "lf_enumerate_device_extensions", [&] {
        if (!count)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "count is NULL"};
        const node::NodeRequirements r = node::LightFieldNode::requirements();
        const auto total = std::uint32_t(r.deviceExtensions.size());
        if (!names) {
            *count = total;
            return LF_SUCCESS;
        }
        const std::uint32_t written = std::min(*count, total);
        for (std::uint32_t i = 0; i < written; ++i)
            names[i] = r.deviceExtensions[i];
        *count = written;
        return written < total ? LF_INCOMPLETE : LF_SUCCESS;
    });
}

lf_result lf_node_create(const lf_node_create_info* info, lf_node* out) {
    const Log log = info ? Log{info->log, info->log_user_data} : Log{};
    return guarded(log, "lf_node_create", [&] {
        requireStruct(info, "lf_node_create_info",
                      offsetof(lf_node_create_info, has_view_disparity_tolerance));
        if (!out)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "the output handle pointer is NULL"};
        *out = nullptr;
        requireStruct(info->vulkan, "lf_vulkan_handles", offsetof(lf_vulkan_handles, fragment_stores));
        const lf_vulkan_handles& v = *info->vulkan;
        if (!v.instance || !v.physical_device || !v.device || !v.queue || !v.get_instance_proc_addr)
            throw AbiError{LF_ERROR_NULL_ARGUMENT,
                           "lf_vulkan_handles has a NULL instance, physical device, device, "
                           "queue or vkGetInstanceProcAddr"};
        gpu::HostVulkan host;
        host.instance = v.instance;
        host.physicalDevice = v.physical_device;
        host.device = v.device;
        host.queueFamily = v.queue_family;
        host.queue = v.queue;
        host.getInstanceProcAddr = v.get_instance_proc_addr;
        host.apiVersion = v.api_version ? v.api_version : VK_API_VERSION_1_1;
        host.debugUtils = v.debug_utils != 0;
        host.enabledFeatures.fragmentStoresAndAtomics =
            holdsMember(v.size, offsetof(lf_vulkan_handles, fragment_stores), sizeof(v.fragment_stores)) &&
            v.fragment_stores != 0;
        node::NodeSettings settings;
        if (info->hypotheses)
            settings.focus.hypotheses = int(info->hypotheses);
        if (info->hybrid_steps)
            settings.hybridSteps = int(info->hybrid_steps);
        if (info->fixed_point_iterations)
            settings.fixedPointIterations = int(info->fixed_point_iterations);
        if (holdsMember(info->size, offsetof(lf_node_create_info, view_disparity_tolerance),
                        sizeof(info->view_disparity_tolerance)) &&
            info->has_view_disparity_tolerance)
            settings.viewDisparityTolerance = viewDisparityTolerance(info->view_disparity_tolerance);
        auto handle = std::make_unique<lf_node_T>();
        handle->log = log;
        handle->node = std::make_unique<node::LightFieldNode>(host, forwardLog(log), settings);
        *out = handle.release();
        return LF_SUCCESS;
    });
}

void lf_node_destroy(lf_node node) {
    if (!node || node->magic != kNodeMagic)
        return;
    for (lf_asset asset : node->assets) {
        asset->asset.reset(); // its GPU data lives on the node's device
        asset->owner = nullptr;
    }
    node->magic = 0;
    delete node;
}

lf_result lf_node_enumerate_resources(lf_node node, uint32_t* count, lf_resource_desc* resources) {
    const Log log = node && node->magic == kNodeMagic ? node->log : Log{};
    return guarded(log, "lf_node_enumerate_resources", [&] {
        lf_node_T& n = requireNode(node);
        if (!count)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "count is NULL"};
        const std::vector<node::ResourceDecl> declared = n.node->reflect();
        const auto total = std::uint32_t(declared.size());
        if (!resources) {
            *count = total;
            return LF_SUCCESS;
        }
        const std::uint32_t written = std::min(*count, total);
        for (std::uint32_t i = 0; i < written; ++i) {
            lf_resource_desc& out = resources[i];
            requireSize(out.size, sizeof(lf_resource_desc), "lf_resource_desc");
            const node::ResourceDecl& d = declared[i];
            std::memset(out.name, 0, sizeof(out.name));
            std::strncpy(out.name, d.name.c_str(), sizeof(out.name) - 1);
            out.kind = kindOf(d.kind);
            out.access = accessOf(d.access);
            out.format = d.format;
            out.layout = d.layout;
            out.stages = d.stages;
            out.access_mask = d.accessMask;
            out.min_count = d.minCount;
            out.max_count = d.maxCount;
        }
        *count = written;
        return written < total ? LF_INCOMPLETE : LF_SUCCESS;
    });
}

lf_result lf_node_compile(lf_node node, const lf_compile_info* info) {
    const Log log = node && node->magic == kNodeMagic ? node->log : Log{};
    return guarded(log, "lf_node_compile", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(info, "lf_compile_info");
        node::CompileDesc desc;
        desc.colourFormat = info->colour_format;
        desc.depthFormat = info->depth_format;
        desc.depth = info->reverse_z ? node::DepthConvention::Reverse : node::DepthConvention::Standard;
        n.node->compile(desc);
        return LF_SUCCESS;
    });
}

lf_result lf_node_execute(lf_node node, const lf_execute_info* info) {
    const Log log = node && node->magic == kNodeMagic ? node->log : Log{};
    return guarded(log, "lf_node_execute", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(info, "lf_execute_info", offsetof(lf_execute_info, camera_cut));
        if (!n.node->compiled())
            throw AbiError{LF_ERROR_NOT_COMPILED, "the node is not compiled (lf_node_compile first)"};
        if (info->command_buffer == VK_NULL_HANDLE)
            throw AbiError{LF_ERROR_NULL_ARGUMENT, "command_buffer is NULL"};
        if (info->view_count == 0 || !info->views)
            throw AbiError{LF_ERROR_MISSING_RESOURCE, "no camera (view_count 0 or views NULL)"};
        if (info->view_count > node::kMaxCameras)
            fail(Errc::InvalidArgument, "view_count ", info->view_count, " (1 to ", node::kMaxCameras, ")");
        std::vector<node::ViewTarget> targets;
        for (std::uint32_t i = 0; i < info->view_count; ++i)
            targets.push_back(viewTarget(info->views[i], i));
        node::ExecuteContext context;
        context.commandBuffer = info->command_buffer;
        context.frame = info->frame;
        context.completedFrame = info->completed_frame;
        context.views = targets;
        context.cameraCut =
            holdsMember(info->size, offsetof(lf_execute_info, camera_cut), sizeof(info->camera_cut)) &&
            info->camera_cut != 0;
        n.node->execute(context);
        return LF_SUCCESS;
    });
}

} // extern "C"
