#include "Scene/SceneResources.hpp"

#include "Core/Error.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Transfer.hpp"
#include "Gpu/UploadRing.hpp"
#include "scene_shared.h"

#include <array>
#include <functional>

namespace lf::scene {
namespace {

template <typename T>
gpu::Buffer hostBuffer(gpu::Context& context, const std::vector<T>& data, VkBufferUsageFlags usage,
                       const char* name) {
    const VkDeviceSize size = std::max<VkDeviceSize>(sizeof(T) * data.size(), 16);
    gpu::Buffer buffer(context, {size, usage, gpu::MemoryKind::Upload, name});
    if (!data.empty())
        buffer.write(std::as_bytes(std::span(data)));
    return buffer;
}

shader::SceneMaterial gpuMaterial(const Material& material) {
    const float mode =
        material.alphaMode == AlphaMode::Opaque ? float(LF_ALPHA_OPAQUE) : float(LF_ALPHA_MASK);
    // BLEND is drawn as a mask at 0.5: the rasteriser does not sort transparent surfaces.
    const float cutoff = material.alphaMode == AlphaMode::Blend ? 0.5f : material.alphaCutoff;
    return {material.baseColorFactor,
            glm::vec4(material.metallicFactor, material.roughnessFactor, cutoff, mode),
            glm::vec4(material.emissiveFactor, 0.0f)};
}

} // namespace

std::vector<DrawItem> collectDraws(const Scene& scene) {
    const std::uint32_t defaultMaterial = std::uint32_t(scene.materials.size());
    std::vector<DrawItem> draws;
    std::function<void(int)> visit = [&](int index) {
        const Node& node = scene.nodes[std::size_t(index)];
        if (node.mesh >= 0) {
            for (const Primitive& primitive : scene.meshes[std::size_t(node.mesh)].primitives) {
                DrawItem item;
                item.node = index;
                item.primitive = primitive;
                item.material = primitive.material >= 0 ? std::uint32_t(primitive.material) : defaultMaterial;
                item.doubleSided =
                    primitive.material >= 0 && scene.materials[std::size_t(primitive.material)].doubleSided;
                if (primitive.indexCount > 0)
                    draws.push_back(item);
            }
        }
        for (int child : node.children)
            visit(child);
    };
    for (int root : scene.rootNodes)
        visit(root);
    return draws;
}

SceneResources::SceneResources(gpu::Context& context, const Scene& scene,
                               const gpu::GraphicsPipeline& pipeline)
    : context_(&context), draws_(collectDraws(scene)) {
    vertices_ = hostBuffer(context, scene.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "lf::scene vertices");
    indices_ = hostBuffer(context, scene.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "lf::scene indices");

    std::vector<shader::SceneMaterial> materials;
    for (const Material& material : scene.materials)
        materials.push_back(gpuMaterial(material));
    materials.push_back(gpuMaterial(Material{})); // glTF's default material: white, metallic 1, rough 1
    materials_ = hostBuffer(context, materials, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "lf::scene materials");
    drawMatrices_ = gpu::Buffer(
        context, {std::max<VkDeviceSize>(sizeof(shader::SceneDraw) * draws_.size(), 16),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryKind::Upload, "lf::scene draws"});
    frame_ = gpu::Buffer(context, {sizeof(shader::SceneFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                   gpu::MemoryKind::Upload, "lf::scene frame"});

    gpu::UploadRing ring(context, 4u << 20, "lf::scene texture uploads");
    std::vector<ImageRGBA8> images = scene.images;
    images.push_back(ImageRGBA8(1, 1)); // white (ImageRGBA8 fills 255)
    for (const ImageRGBA8& pixels : images) {
        gpu::Image image(context, {std::uint32_t(pixels.width), std::uint32_t(pixels.height), 1,
                                   VK_FORMAT_R8G8B8A8_UNORM,
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, false,
                                   "lf::scene texture"});
        gpu::uploadImage(context, ring, image, 0, pixels, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        ring.release(context.completedSubmissions());
        textures_.push_back(std::move(image));
    }
    for (const gpu::Filter filter : {gpu::Filter::Linear, gpu::Filter::Nearest})
        for (const gpu::Addressing addressing : {gpu::Addressing::Repeat, gpu::Addressing::ClampToEdge})
            samplers_.emplace_back(context, filter, "lf::scene texture sampler", addressing);

    sets_ = gpu::DescriptorArena(context, std::uint32_t(materials.size()) + 1, "lf::scene descriptor sets");
    const std::array<gpu::DescriptorWrite, 3> frameWrites{
        gpu::DescriptorWrite::uniformBuffer(0, frame_), gpu::DescriptorWrite::storageBuffer(1, drawMatrices_),
        gpu::DescriptorWrite::storageBuffer(2, materials_)};
    frameSet_ = pipeline.allocateSet(sets_, 0, frameWrites);
    for (std::size_t m = 0; m < materials.size(); ++m) {
        std::size_t image = textures_.size() - 1; // white
        std::size_t sampler = 0;
        if (m < scene.materials.size() && scene.materials[m].baseColorTexture >= 0) {
            const Texture& texture = scene.textures[std::size_t(scene.materials[m].baseColorTexture)];
            image = std::size_t(texture.image);
            sampler = std::size_t(texture.nearest) * 2 + std::size_t(texture.clampToEdge);
        }
        gpu::DescriptorWrite write;
        write.binding = 0;
        write.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        write.image = textures_[image].descriptor(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                  samplers_[sampler].handle());
        materialSets_.push_back(pipeline.allocateSet(sets_, 1, std::span(&write, 1)));
    }
}

} // namespace lf::scene
