#pragma once
// A scene's data on the GPU: one vertex and one index buffer for all meshes, textures with their samplers,
// the material table, the per-frame uniforms and the per-draw matrices, and the descriptor sets binding
// them. Host-visible buffers are written directly, so one frame may be in flight at a time (the hostless
// host and the capture wait for each frame).
#include "Gpu/Buffer.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/GraphicsPipeline.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Scene/SceneModel.hpp"

#include <vector>

namespace lf::scene {

// One primitive of one node: what the rasteriser draws.
struct DrawItem {
    int node = -1;
    Primitive primitive;
    std::uint32_t material = 0; // index into the GPU material table (the last entry is glTF's default)
    bool doubleSided = false;
};

// The draws of every mesh node reachable from the scene's roots, in traversal order.
std::vector<DrawItem> collectDraws(const Scene& scene);

class SceneResources {
public:
    // The sets are of `pipeline`'s layouts: set 0 (frame UBO, draws, materials), set 1 (base colour texture).
    SceneResources(gpu::Context& context, const Scene& scene, const gpu::GraphicsPipeline& pipeline);
    SceneResources(const SceneResources&) = delete;
    SceneResources& operator=(const SceneResources&) = delete;

    const std::vector<DrawItem>& draws() const { return draws_; }
    VkBuffer vertexBuffer() const { return vertices_.handle(); }
    VkBuffer indexBuffer() const { return indices_.handle(); }
    VkDescriptorSet frameSet() const { return frameSet_; }
    VkDescriptorSet materialSet(std::uint32_t material) const { return materialSets_[material]; }
    gpu::Buffer& frameBuffer() { return frame_; }
    gpu::Buffer& drawBuffer() { return drawMatrices_; }

private:
    gpu::Context* context_;
    std::vector<DrawItem> draws_;
    gpu::Buffer vertices_;
    gpu::Buffer indices_;
    gpu::Buffer materials_;
    gpu::Buffer drawMatrices_;
    gpu::Buffer frame_;
    std::vector<gpu::Image> textures_;   // scene images, then a white 1x1 for untextured materials
    std::vector<gpu::Sampler> samplers_; // index: nearest * 2 + clamp
    gpu::DescriptorArena sets_;          // the frame's set and one per material, as long as the scene lives
    VkDescriptorSet frameSet_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materialSets_;
};

} // namespace lf::scene
