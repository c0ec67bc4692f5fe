#pragma once
// A VkSampler: linear or nearest filtering, clamp-to-edge addressing, normalised coordinates, no mips.
// Out-of-image policies (mirror, alternate, ...) are implemented in the shaders, so clamp is all we need.
#include <vulkan/vulkan.h>

#include <string>

namespace lf::gpu {

class Context;

enum class Filter { Linear, Nearest };

class Sampler {
public:
    Sampler() = default;
    Sampler(const Context& context, Filter filter, const std::string& name = {});
    ~Sampler();
    Sampler(Sampler&& other) noexcept;
    Sampler& operator=(Sampler&& other) noexcept;
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;

    VkSampler handle() const { return sampler_; }
    bool valid() const { return sampler_ != VK_NULL_HANDLE; }

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

} // namespace lf::gpu
