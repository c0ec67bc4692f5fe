#pragma once
// A VkSampler: linear (trilinear where the image has mips) or nearest filtering (level 0 only), clamp-to-edge
// (or repeat) addressing, normalised coordinates. The light field's out-of-image policies (mirror, alternate,
// ...) are implemented in the shaders, so clamp is all they need; repeat is for textures of scenes.
#include <vulkan/vulkan.h>

#include <string>

namespace lf::gpu {

class Context;

enum class Filter { Linear, Nearest };
enum class Addressing { ClampToEdge, Repeat };

class Sampler {
public:
    Sampler() = default;
    Sampler(const Context& context, Filter filter, const std::string& name = {},
            Addressing addressing = Addressing::ClampToEdge);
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
