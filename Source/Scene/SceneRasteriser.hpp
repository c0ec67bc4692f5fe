#pragma once
// The small Vulkan rasteriser of glTF scenes: one render pass (colour, world position + view depth, depth),
// two pipelines (back-face culled, double-sided), one draw per mesh primitive. Works on any Vulkan 1.1
// device whose context queue has graphics (lavapipe included). record() only records, so a host can draw
// light fields into the same target afterwards; render() is the hostless submit-wait-readback.
#include "Core/Image.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/GraphicsPipeline.hpp"
#include "Gpu/RenderPass.hpp"
#include "Scene/Camera.hpp"
#include "Scene/RenderTarget.hpp"
#include "Scene/SceneResources.hpp"

#include <memory>

namespace lf::scene {

struct Lighting {
    glm::vec3 direction{0.35f, 0.85f, 0.4f}; // towards the light, world space
    glm::vec3 colour{0.85f};
    glm::vec3 ambient{0.3f};
    glm::vec3 sky{0.62f, 0.72f, 0.88f};
    glm::vec3 ground{0.28f, 0.25f, 0.22f};
    glm::vec4 clear{0.62f, 0.72f, 0.88f, 1.0f}; // background colour
};

struct RenderedFrame {
    ImageRGBA8 colour;
    ImageF position; // 4 channels: world xyz and view depth (metres); depth 0 where no geometry was drawn
};

class SceneRasteriser {
public:
    // Throws lf::Error when the device cannot rasterise (no graphics queue) or creation fails; what it made
    // up to then is released.
    SceneRasteriser(gpu::Context& context, const Scene& scene);
    SceneRasteriser(const SceneRasteriser&) = delete;
    SceneRasteriser& operator=(const SceneRasteriser&) = delete;

    std::unique_ptr<RenderTarget> createTarget(std::uint32_t width, std::uint32_t height) const;

    // Records the opaque pass into `cmd`: clears and draws every mesh of the scene at the node matrices
    // `world` (SceneAnimation) as seen by `camera`. Leaves the target as RenderTarget.hpp describes.
    void record(VkCommandBuffer cmd, RenderTarget& target, const Camera& camera,
                const std::vector<glm::mat4>& world, const Lighting& lighting);

    // Hostless: record, submit, wait, read the colour (and, when asked, the position image) back.
    RenderedFrame render(RenderTarget& target, const Camera& camera, const std::vector<glm::mat4>& world,
                         const Lighting& lighting, bool readPositions = false);

    gpu::Context& context() const { return *context_; }
    const gpu::RenderPass& renderPass() const { return renderPass_; }

private:
    gpu::Context* context_;
    const Scene* scene_;
    gpu::RenderPass renderPass_;
    gpu::GraphicsPipeline culled_;      // back faces culled
    gpu::GraphicsPipeline doubleSided_; // glTF doubleSided materials
    SceneResources resources_;          // its sets are of the pipelines' (identical) set layouts
};

} // namespace lf::scene
