#pragma once
// A device whose object creations are counted and can be made to fail, for tests that a failure at any
// step of building something releases everything built before it. It is another Context's device adopted
// through a vkGetInstanceProcAddr that hands out wrappers of the create / destroy entry points (the way a
// host may supply the dispatch table): the wrappers count the live objects of each kind and fail the Nth
// creation with VK_ERROR_OUT_OF_DEVICE_MEMORY before the driver or the validation layer sees it.
// One CountedDevice at a time (the wrappers are plain functions, so their state is the test's global).
#include "Gpu/Context.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>

namespace lf::test {

namespace counted {

struct State {
    PFN_vkGetInstanceProcAddr realGetInstanceProcAddr = nullptr;
    PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;
    gpu::DeviceFunctions real; // the adopted device's own entry points
    int failAt = 0;            // the creation call that fails, counted from 1; 0: none
    int calls = 0;
    std::string failedCall;
    std::map<std::string, int> live;

    bool fails(const char* call) {
        if (++calls != failAt)
            return false;
        failedCall = call;
        return true;
    }
};

inline State*& state() {
    static State* current = nullptr;
    return current;
}

// vkCreateX / vkDestroyX (or vkAllocateMemory / vkFreeMemory) of one kind of object, counted as `kind`.
#define LF_COUNTED_OBJECT(create, destroy, kind, Handle, Info)                                               \
    inline VKAPI_ATTR VkResult VKAPI_CALL create(VkDevice device, const Info* info,                          \
                                                 const VkAllocationCallbacks* allocator, Handle* out) {      \
        if (state()->fails(#create)) {                                                                       \
            *out = VK_NULL_HANDLE;                                                                           \
            return VK_ERROR_OUT_OF_DEVICE_MEMORY;                                                            \
        }                                                                                                    \
        const VkResult result = state()->real.create(device, info, allocator, out);                          \
        if (result == VK_SUCCESS)                                                                            \
            ++state()->live[kind];                                                                           \
        return result;                                                                                       \
    }                                                                                                        \
    inline VKAPI_ATTR void VKAPI_CALL destroy(VkDevice device, Handle handle,                                \
                                              const VkAllocationCallbacks* allocator) {                      \
        if (handle != VK_NULL_HANDLE)                                                                        \
            --state()->live[kind];                                                                           \
        state()->real.destroy(device, handle, allocator);                                                    \
    }
#define LF_COUNTED_KIND(Kind, Info) LF_COUNTED_OBJECT(vkCreate##Kind, vkDestroy##Kind, #Kind, Vk##Kind, Info)

LF_COUNTED_KIND(ShaderModule, VkShaderModuleCreateInfo)
LF_COUNTED_KIND(DescriptorSetLayout, VkDescriptorSetLayoutCreateInfo)
LF_COUNTED_KIND(PipelineLayout, VkPipelineLayoutCreateInfo)
LF_COUNTED_KIND(RenderPass, VkRenderPassCreateInfo)
LF_COUNTED_KIND(Framebuffer, VkFramebufferCreateInfo)
LF_COUNTED_KIND(Image, VkImageCreateInfo)
LF_COUNTED_KIND(ImageView, VkImageViewCreateInfo)
LF_COUNTED_KIND(Buffer, VkBufferCreateInfo)
LF_COUNTED_KIND(Sampler, VkSamplerCreateInfo)
LF_COUNTED_KIND(DescriptorPool, VkDescriptorPoolCreateInfo)
LF_COUNTED_KIND(CommandPool, VkCommandPoolCreateInfo)
LF_COUNTED_KIND(Fence, VkFenceCreateInfo)
LF_COUNTED_KIND(QueryPool, VkQueryPoolCreateInfo)
LF_COUNTED_OBJECT(vkAllocateMemory, vkFreeMemory, "DeviceMemory", VkDeviceMemory, VkMemoryAllocateInfo)
#undef LF_COUNTED_KIND
#undef LF_COUNTED_OBJECT

// Both pipeline kinds are destroyed by vkDestroyPipeline, counted as "Pipeline".
template <bool Graphics, typename Info>
VKAPI_ATTR VkResult VKAPI_CALL createPipelines(VkDevice device, VkPipelineCache cache, std::uint32_t count,
                                               const Info* infos, const VkAllocationCallbacks* allocator,
                                               VkPipeline* out) {
    if (state()->fails(Graphics ? "vkCreateGraphicsPipelines" : "vkCreateComputePipelines")) {
        for (std::uint32_t i = 0; i < count; ++i)
            out[i] = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    const VkResult result =
        Graphics ? state()->real.vkCreateGraphicsPipelines(
                       device, cache, count, reinterpret_cast<const VkGraphicsPipelineCreateInfo*>(infos),
                       allocator, out)
                 : state()->real.vkCreateComputePipelines(
                       device, cache, count, reinterpret_cast<const VkComputePipelineCreateInfo*>(infos),
                       allocator, out);
    if (result == VK_SUCCESS)
        state()->live["Pipeline"] += int(count);
    return result;
}

inline VKAPI_ATTR void VKAPI_CALL vkDestroyPipeline(VkDevice device, VkPipeline pipeline,
                                                    const VkAllocationCallbacks* allocator) {
    if (pipeline != VK_NULL_HANDLE)
        --state()->live["Pipeline"];
    state()->real.vkDestroyPipeline(device, pipeline, allocator);
}

inline PFN_vkVoidFunction wrapper(const char* name) {
#define LF_COUNTED_ENTRY(function)                                                                           \
    if (std::strcmp(name, #function) == 0)                                                                   \
        return reinterpret_cast<PFN_vkVoidFunction>(&function);
#define LF_COUNTED_PAIR(Kind) LF_COUNTED_ENTRY(vkCreate##Kind) LF_COUNTED_ENTRY(vkDestroy##Kind)
    LF_COUNTED_PAIR(ShaderModule)
    LF_COUNTED_PAIR(DescriptorSetLayout)
    LF_COUNTED_PAIR(PipelineLayout)
    LF_COUNTED_PAIR(RenderPass)
    LF_COUNTED_PAIR(Framebuffer)
    LF_COUNTED_PAIR(Image)
    LF_COUNTED_PAIR(ImageView)
    LF_COUNTED_PAIR(Buffer)
    LF_COUNTED_PAIR(Sampler)
    LF_COUNTED_PAIR(DescriptorPool)
    LF_COUNTED_PAIR(CommandPool)
    LF_COUNTED_PAIR(Fence)
    LF_COUNTED_PAIR(QueryPool)
    LF_COUNTED_ENTRY(vkAllocateMemory)
    LF_COUNTED_ENTRY(vkFreeMemory)
    LF_COUNTED_ENTRY(vkDestroyPipeline)
#undef LF_COUNTED_PAIR
#undef LF_COUNTED_ENTRY
    if (std::strcmp(name, "vkCreateGraphicsPipelines") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&createPipelines<true, VkGraphicsPipelineCreateInfo>);
    if (std::strcmp(name, "vkCreateComputePipelines") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&createPipelines<false, VkComputePipelineCreateInfo>);
    return nullptr;
}

inline VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction counted = wrapper(name))
        return counted;
    return state()->realGetDeviceProcAddr(device, name);
}

inline VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&getDeviceProcAddr);
    return state()->realGetInstanceProcAddr(instance, name);
}

} // namespace counted

class CountedDevice {
public:
    // Adopts `real`'s device (which must outlive this) through the counting wrappers.
    explicit CountedDevice(const gpu::Context& real, gpu::LogCallback log = {}) {
        REQUIRE(counted::state() == nullptr);
        state_.realGetInstanceProcAddr = real.vki().vkGetInstanceProcAddr;
        state_.realGetDeviceProcAddr = real.vki().vkGetDeviceProcAddr;
        state_.real = real.vk();
        counted::state() = &state_;
        gpu::HostVulkan host = gpu::hostVulkanOf(real);
        host.getInstanceProcAddr = &counted::getInstanceProcAddr;
        context_ = std::make_unique<gpu::Context>(host, std::move(log));
    }
    ~CountedDevice() {
        context_.reset();
        counted::state() = nullptr;
    }
    CountedDevice(const CountedDevice&) = delete;
    CountedDevice& operator=(const CountedDevice&) = delete;

    gpu::Context& context() { return *context_; }

    // The `n`th creation call from now fails (1: the next one); 0: none. Restarts creations().
    void failCreation(int n) {
        state_.failAt = n;
        state_.calls = 0;
        state_.failedCall.clear();
    }
    int creations() const { return state_.calls; }
    const std::string& failedCall() const { return state_.failedCall; }

    int liveObjects() const {
        int total = 0;
        for (const auto& [kind, count] : state_.live)
            total += count;
        return total;
    }
    std::string liveByKind() const {
        std::ostringstream text;
        for (const auto& [kind, count] : state_.live)
            if (count != 0)
                text << kind << " " << count << "; ";
        return text.str();
    }

private:
    counted::State state_;
    std::unique_ptr<gpu::Context> context_;
};

} // namespace lf::test
