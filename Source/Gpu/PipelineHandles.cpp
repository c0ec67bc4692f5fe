#include "Gpu/PipelineHandles.hpp"

#include "Gpu/Context.hpp"

#include <utility>

namespace lf::gpu {

PipelineHandles::PipelineHandles(PipelineHandles&& other) noexcept
    : context(std::exchange(other.context, nullptr)),
      setLayout(std::exchange(other.setLayout, VK_NULL_HANDLE)),
      layout(std::exchange(other.layout, VK_NULL_HANDLE)),
      pipeline(std::exchange(other.pipeline, VK_NULL_HANDLE)) {}

PipelineHandles& PipelineHandles::operator=(PipelineHandles&& other) noexcept {
    if (this != &other) {
        reset();
        context = std::exchange(other.context, nullptr);
        setLayout = std::exchange(other.setLayout, VK_NULL_HANDLE);
        layout = std::exchange(other.layout, VK_NULL_HANDLE);
        pipeline = std::exchange(other.pipeline, VK_NULL_HANDLE);
    }
    return *this;
}

void PipelineHandles::reset() noexcept {
    if (!context)
        return;
    const DeviceFunctions& vk = context->vk();
    if (pipeline != VK_NULL_HANDLE)
        vk.vkDestroyPipeline(context->device(), pipeline, nullptr);
    if (layout != VK_NULL_HANDLE)
        vk.vkDestroyPipelineLayout(context->device(), layout, nullptr);
    if (setLayout != VK_NULL_HANDLE)
        vk.vkDestroyDescriptorSetLayout(context->device(), setLayout, nullptr);
    pipeline = VK_NULL_HANDLE;
    layout = VK_NULL_HANDLE;
    setLayout = VK_NULL_HANDLE;
}

} // namespace lf::gpu
