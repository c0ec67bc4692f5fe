#include "Node/ViewLevels/ViewLevels.hpp"

#include "lf_shaders/Shaders.hpp"
#include "lf_shared.h"
#include "node_shared.h"

namespace lf::node {

static_assert(ViewLevels::kLevels == LF_NODE_VIEW_LEVELS, "the chain's length is written once per language");

namespace {

constexpr VkPipelineStageFlags kShaders =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;

} // namespace

void recordDownsample(VkCommandBuffer cmd, const gpu::ComputePipeline& prepare, VkDescriptorSet set,
                      int sourceWidth, int sourceHeight, const gpu::Image& target,
                      std::span<const int> slots) {
    lf::shader::ViewPreparePush push{};
    push.sourceSize = {sourceWidth, sourceHeight};
    push.targetSize = {int(target.width()), int(target.height())};
    push.downsample = 1;
    for (std::size_t s = 0; s < slots.size();) {
        std::size_t end = s + 1;
        while (end < slots.size() && slots[end] == slots[end - 1] + 1)
            ++end;
        push.firstLayer = slots[s];
        prepare.dispatch(cmd, set, push, gpu::groupCount(target.width(), LF_SCAN_GROUP),
                         gpu::groupCount(target.height(), LF_SCAN_GROUP), std::uint32_t(end - s));
        s = end;
    }
}

ViewLevels::ViewLevels(const gpu::Context& context, const gpu::Image& coarse, const std::string& name)
    : nearest_(context, gpu::Filter::Nearest, name + " level sampler"),
      arena_(context, kMadeLevels, name + " level sets"), width1_(int(coarse.width())),
      height1_(int(coarse.height())) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_shaders::spirv("view_prepare");
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    desc.pushConstantSize = sizeof(lf::shader::ViewPreparePush);
    desc.name = name + " view levels";
    prepare_ = gpu::ComputePipeline(context, desc);
    std::uint32_t width = coarse.width();
    std::uint32_t height = coarse.height();
    const gpu::Image* above = &coarse;
    for (int i = 0; i < kMadeLevels; ++i) {
        width = (width + 1) / 2; // as the coarse level: texel j covers texels 2j − 1 .. 2j + 2 above
        height = (height + 1) / 2;
        gpu::ImageDesc image;
        image.width = width;
        image.height = height;
        image.layers = coarse.layers();
        image.format = VK_FORMAT_R16G16B16A16_SFLOAT;
        image.usage =
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        image.arrayView = true;
        image.name = name + " view level " + std::to_string(i + 2);
        levels_[std::size_t(i)] = gpu::Image(context, image);
        const gpu::DescriptorWrite writes[] = {
            gpu::DescriptorWrite::sampledImage(0, *above, nearest_),
            gpu::DescriptorWrite::storageImage(1, levels_[std::size_t(i)])};
        sets_[std::size_t(i)] = prepare_.allocateSet(arena_, writes);
        above = &levels_[std::size_t(i)];
    }
}

void ViewLevels::record(VkCommandBuffer cmd, std::span<const int> slots) {
    if (!valid())
        return;
    int sourceWidth = width1_;
    int sourceHeight = height1_;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
        gpu::Image& target = levels_[i];
        target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        recordDownsample(cmd, prepare_, sets_[i], sourceWidth, sourceHeight, target, slots);
        // Read by the next level's dispatch and by the passes.
        target.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
        sourceWidth = int(target.width());
        sourceHeight = int(target.height());
    }
}

const gpu::Image& ViewLevels::level(int i, const gpu::Image& fallback) const {
    return valid() ? levels_[std::size_t(i)] : fallback;
}

std::uint64_t ViewLevels::bytes() const {
    std::uint64_t total = 0;
    for (const gpu::Image& level : levels_)
        if (level.valid())
            total += std::uint64_t(level.width()) * level.height() * level.layers() * 8; // RGBA16F
    return total;
}

} // namespace lf::node
