#include "Node/ViewLevels/ViewLevels.hpp"

#include "lf_node_shaders/Shaders.hpp"
#include "lf_shared.h"
#include "node_shared.h"

#include <algorithm>

namespace lf::node {

static_assert(ViewLevels::kLevels == LF_NODE_VIEW_LEVELS, "the chain's length is written once per language");

namespace {

constexpr VkPipelineStageFlags kShaders =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags kReadWrite = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;

} // namespace

void recordDownsample(VkCommandBuffer cmd, const gpu::ComputePipeline& prepare, VkDescriptorSet set,
                      int sourceWidth, int sourceHeight, int targetWidth, int targetHeight,
                      std::span<const int> slots) {
    lf::shader::ViewPreparePush push{};
    push.sourceSize = {sourceWidth, sourceHeight};
    push.targetSize = {targetWidth, targetHeight};
    push.downsample = 1;
    for (std::size_t s = 0; s < slots.size();) {
        std::size_t end = s + 1;
        while (end < slots.size() && slots[end] == slots[end - 1] + 1)
            ++end;
        push.firstLayer = slots[s];
        prepare.dispatch(cmd, set, push, gpu::groupCount(std::uint32_t(targetWidth), LF_SCAN_GROUP),
                         gpu::groupCount(std::uint32_t(targetHeight), LF_SCAN_GROUP), std::uint32_t(end - s));
        s = end;
    }
}

std::uint32_t ViewLevels::levelsFor(int width, int height) {
    std::uint32_t levels = 1;
    while (levels < std::uint32_t(kLevels) && (std::max(width, height) >> levels) > 0)
        ++levels;
    return levels;
}

ViewLevels::ViewLevels(const gpu::Context& context, const gpu::Image& views, const std::string& name)
    : nearest_(context, gpu::Filter::Nearest, name + " level sampler"),
      arena_(context, std::uint32_t(kLevels), name + " level sets") {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_node_shaders::spirv("view_prepare_rgba8");
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    desc.pushConstantSize = sizeof(lf::shader::ViewPreparePush);
    desc.name = name + " view levels";
    prepare_ = gpu::ComputePipeline(context, desc);
    for (std::uint32_t level = 1; level < views.mipLevels(); ++level) {
        // While the levels are made the whole array is in GENERAL layout: each dispatch reads the level above
        // and writes its own.
        gpu::DescriptorWrite writes[] = {
            gpu::DescriptorWrite::sampledImage(0, views, nearest_, VK_IMAGE_LAYOUT_GENERAL),
            gpu::DescriptorWrite::storageImage(1, views)};
        writes[0].image.imageView = views.levelView(level - 1);
        writes[1].image.imageView = views.levelView(level);
        sets_.push_back(prepare_.allocateSet(arena_, writes));
    }
}

void ViewLevels::record(VkCommandBuffer cmd, gpu::Image& views, std::span<const int> slots) {
    if (!valid())
        return;
    if (!slots.empty()) {
        for (std::size_t i = 0; i < sets_.size(); ++i) {
            const auto above = std::uint32_t(i);
            // Waits for the upload (or the level above) and for earlier reads of the level it writes.
            views.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, kReadWrite);
            recordDownsample(cmd, prepare_, sets_[i], int(views.width(above)), int(views.height(above)),
                             int(views.width(above + 1)), int(views.height(above + 1)), slots);
        }
    }
    views.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
}

std::uint64_t levelBytes(const gpu::Image& views) {
    std::uint64_t total = 0;
    for (std::uint32_t level = 1; level < views.mipLevels(); ++level)
        total += std::uint64_t(views.width(level)) * views.height(level) * views.layers() * 4; // RGBA8
    return total;
}

} // namespace lf::node
