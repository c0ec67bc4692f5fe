#include "Gpu/Sampler.hpp"

#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>

namespace lf::gpu {

Sampler::Sampler(const Context& context, Filter filter, const std::string& name, Addressing addressing)
    : context_(&context) {
    const VkFilter vkFilter = filter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = vkFilter;
    info.minFilter = vkFilter;
    // Linear filtering is trilinear on an image with mips (textureLod between two levels); an image of one
    // level samples the same either way.
    info.mipmapMode =
        filter == Filter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    const VkSamplerAddressMode mode = addressing == Addressing::Repeat
                                          ? VK_SAMPLER_ADDRESS_MODE_REPEAT
                                          : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeU = mode;
    info.addressModeV = mode;
    info.addressModeW = mode;
    info.maxLod = filter == Filter::Linear ? VK_LOD_CLAMP_NONE : 0.0f;
    info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    check(context.vk().vkCreateSampler(context.device(), &info, nullptr, &sampler_), "vkCreateSampler");
    context.setDebugName(VK_OBJECT_TYPE_SAMPLER, sampler_, name);
}

Sampler::~Sampler() {
    release();
}

Sampler::Sampler(Sampler&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      sampler_(std::exchange(other.sampler_, VK_NULL_HANDLE)) {}

Sampler& Sampler::operator=(Sampler&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        sampler_ = std::exchange(other.sampler_, VK_NULL_HANDLE);
    }
    return *this;
}

void Sampler::release() noexcept {
    if (context_ && sampler_ != VK_NULL_HANDLE)
        context_->vk().vkDestroySampler(context_->device(), sampler_, nullptr);
    sampler_ = VK_NULL_HANDLE;
}

} // namespace lf::gpu
