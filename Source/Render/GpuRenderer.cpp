#include "Render/GpuRenderer.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Transfer.hpp"
#include "Render/ColourSpace.hpp"
#include "Render/FocusRangeEstimate.hpp"
#include "Render/GpuPasses.hpp"
#include "Render/ScanSettings.hpp"
#include "lf_shaders/Shaders.hpp"
#include "lf_shared.h"

#include <glm/gtc/packing.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <utility>

namespace lf {

namespace {

namespace sh = lf::shader;

constexpr VkPipelineStageFlags kCompute = kComputeStage;
constexpr VkDeviceSize kRingBytes = VkDeviceSize(32) << 20;

// Timestamp query slots of one submission.
enum Stamp : std::uint32_t { kBegin, kScanned, kFiltered, kSynthesised, kPostEffects, kStampCount };

std::span<const std::uint32_t> spirv(std::string_view name) {
    return shaders::lf_shaders::spirv(name);
}

// A pass' parameter block. Storage, not uniform: lavapipe recompiles a shader whose branches or loop bounds
// read uniforms at every bind (lf_shared.h "Control values").
gpu::Buffer makeBlockBuffer(const gpu::Context& context, VkDeviceSize bytes, const char* name) {
    return gpu::Buffer(context, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryKind::Upload, name});
}

// Synthesis' and block cost's blocks: the ViewSet, then the pass' parameters.
constexpr VkDeviceSize kParamsOffset = sizeof(sh::ViewSet);

void requireFocusMap(const ImageF& map) {
    if (map.channels != 1 || map.empty()) {
        fail(Errc::InvalidArgument, "a focus map has one channel and at least one texel, got ", map.width,
             " x ", map.height, " x ", map.channels);
    }
}

} // namespace

GpuRenderer::GpuRenderer(gpu::Context& context, const LightField& lightField)
    : context_(context), grid_(lightField.grid), ring_(context, kRingBytes, "lf::GpuRenderer upload ring"),
      linear_(context, gpu::Filter::Linear, "lf::GpuRenderer view sampler"),
      blockCostBlock_(makeBlockBuffer(context, kParamsOffset + sizeof(sh::BlockCostParams),
                                      "lf::GpuRenderer block-cost block")),
      scanBlock_(makeBlockBuffer(context, sizeof(sh::FocusScanUniforms), "lf::GpuRenderer scan block")),
      synthesisBlock_(makeBlockBuffer(context, kParamsOffset + sizeof(sh::SynthesisParams),
                                      "lf::GpuRenderer synthesis block")),
      timestamps_(context, kStampCount), sets_(context, 32, "lf::GpuRenderer descriptor sets"),
      filters_(context), depthOfField_(context) {
    const std::size_t count = lightField.views.size();
    if (count != std::size_t(grid_.viewCount())) {
        fail(Errc::InvalidArgument, "light field has ", count, " views, its grid needs ", grid_.viewCount());
    }
    if (count > context.limits().maxImageArrayLayers) {
        fail(Errc::Unsupported, "light field has ", count, " views; the device '", context.deviceName(),
             "' holds at most ", context.limits().maxImageArrayLayers, " layers in one image");
    }
    const std::uint32_t maxSide = context.limits().maxImageDimension2D;
    if (std::uint32_t(grid_.width) > maxSide || std::uint32_t(grid_.height) > maxSide) {
        fail(Errc::Unsupported, "views of ", grid_.width, " x ", grid_.height, " px exceed the device's ",
             maxSide, " px limit");
    }
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(grid_.width);
    desc.height = std::uint32_t(grid_.height);
    desc.layers = std::uint32_t(count);
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.arrayView = true;
    desc.name = "lf::GpuRenderer views";
    views_ = gpu::Image(context, desc);
    for (std::size_t i = 0; i < count; ++i) {
        gpu::uploadImage(context, ring_, views_, std::uint32_t(i), lightField.views[i]);
    }
    colour_ = makeColour();

    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    prepare_ = makeShaderPipeline(context, "view_prepare", {{0, sampled}, {1, storageImage}},
                                  sizeof(sh::ViewPreparePush));
    synthesis_ = makeShaderPipeline(
        context, "synthesis", {{0, sampled}, {1, storageBuffer}, {2, storageImage}, {3, storageImage}}, 0);
    copy_ =
        makeShaderPipeline(context, "copy_texture", {{0, sampled}, {1, storageImage}}, sizeof(sh::CopyPush));
    blockCost_ = makeShaderPipeline(
        context, "block_cost", {{0, sampled}, {1, storageBuffer}, {2, storageBuffer}, {3, storageBuffer}}, 0);
}

sh::ViewSet GpuRenderer::viewSet(std::span<const WeightedView> views, const NovelView& at) const {
    sh::ViewSet set{};
    const float rho = float(grid_.rowRatio());
    for (std::size_t i = 0; i < views.size(); ++i) {
        const WeightedView& v = views[i];
        set.views[i] = glm::vec4(float(v.row * grid_.columns + v.column), float(v.column) - at.column,
                                 (float(v.row) - at.row) * rho, v.weight);
    }
    return set;
}

void GpuRenderer::writeViewSet(gpu::Buffer& buffer, std::span<const WeightedView> views,
                               const NovelView& at) const {
    const sh::ViewSet set = viewSet(views, at);
    buffer.write(std::as_bytes(std::span(&set, 1)));
}

gpu::Image GpuRenderer::makeMap(int width, int height, const char* name) const {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.format = VK_FORMAT_R32_SFLOAT;
    desc.usage =
        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.name = name;
    return gpu::Image(context_, desc);
}

void GpuRenderer::recordSynthesis(VkCommandBuffer cmd, const NovelView& at, gpu::Image& map,
                                  gpu::Image& colour, const ViewBlending& blending) {
    const auto four = nearestFourViews(grid_, at.column, at.row);
    writeViewSet(synthesisBlock_, four, at);
    sh::SynthesisParams params{};
    params.outputSize = {grid_.width, grid_.height};
    params.mapSize = {int(map.width()), int(map.height())};
    params.nativeSize = {float(grid_.width), float(grid_.height)};
    params.edges = int(blending.edges);
    params.blendSigma = blending.sigma;
    params.resampling = int(blending.resampling);
    synthesisBlock_.write(std::as_bytes(std::span(&params, 1)), kParamsOffset);
    map.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    colour.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
    const gpu::DescriptorWrite writes[] = {
        gpu::DescriptorWrite::sampledImage(0, views_, linear_),
        gpu::DescriptorWrite::storageBuffer(1, synthesisBlock_),
        gpu::DescriptorWrite::storageImage(2, map),
        gpu::DescriptorWrite::storageImage(3, colour),
    };
    const VkDescriptorSet set = synthesis_.allocateSet(sets_, writes);
    synthesis_.dispatch(cmd, set, std::span<const std::byte>{},
                        gpu::groupCount(std::uint32_t(grid_.width), LF_SCAN_GROUP),
                        gpu::groupCount(std::uint32_t(grid_.height), LF_SCAN_GROUP));
}

std::vector<float> GpuRenderer::blockCosts(const NovelView& at, std::span<const float> disparities) {
    const int blocksX = (grid_.width + kRangeBlockSize - 1) / kRangeBlockSize;
    const int blocksY = (grid_.height + kRangeBlockSize - 1) / kRangeBlockSize;
    const std::size_t n = disparities.size();
    std::vector<float> costs(std::size_t(blocksX) * std::size_t(blocksY) * n);

    gpu::Buffer disparityBuffer(context_,
                                {VkDeviceSize(n * sizeof(float)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                 gpu::MemoryKind::Upload, "lf::GpuRenderer block-cost disparities"});
    disparityBuffer.write(std::as_bytes(disparities));
    gpu::Buffer costBuffer(context_,
                           {VkDeviceSize(costs.size() * sizeof(float)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            gpu::MemoryKind::Readback, "lf::GpuRenderer block costs"});
    const auto four = nearestFourViews(grid_, at.column, at.row);
    writeViewSet(blockCostBlock_, four, at);
    sh::BlockCostParams params{};
    params.imageSize = {grid_.width, grid_.height};
    params.blocksX = blocksX;
    params.hypotheses = int(n);
    blockCostBlock_.write(std::as_bytes(std::span(&params, 1)), kParamsOffset);

    sets_.reset();
    const gpu::DescriptorWrite writes[] = {
        gpu::DescriptorWrite::sampledImage(0, views_, linear_),
        gpu::DescriptorWrite::storageBuffer(1, blockCostBlock_),
        gpu::DescriptorWrite::storageBuffer(2, disparityBuffer),
        gpu::DescriptorWrite::storageBuffer(3, costBuffer),
    };
    const VkDescriptorSet set = blockCost_.allocateSet(sets_, writes);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        timestamps_.write(cmd, kBegin, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        blockCost_.dispatch(cmd, set, std::span<const std::byte>{}, std::uint32_t(blocksX),
                            std::uint32_t(blocksY));
        timestamps_.write(cmd, kScanned);
        gpu::bufferBarrier(context_.vk(), cmd, costBuffer.handle(), kCompute, VK_ACCESS_SHADER_WRITE_BIT,
                           VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    });
    lastBlockCostMs_ = timestamps_.elapsedMs(kBegin, kScanned).value_or(0.0);
    costBuffer.read(std::as_writable_bytes(std::span(costs)));
    return costs;
}

FocusRange GpuRenderer::automaticRange() {
    if (automaticRange_) {
        return *automaticRange_;
    }
    const CentralCell centre = centralCell(grid_);
    const std::vector<float> disparities = wideScanDisparities(grid_.width, grid_.height);
    automaticRange_ = rangeFromBlockCosts(blockCosts({centre.column, centre.row}, disparities), disparities);
    return *automaticRange_;
}

ImageF GpuRenderer::synthesise(const NovelView& at, const ImageF& focusMap, const ViewBlending& blending,
                               const std::optional<DefocusKernel>& depthOfField) {
    requireFocusMap(focusMap);
    gpu::Image map = makeMap(focusMap.width, focusMap.height, "lf::GpuRenderer given focus map");
    gpu::Image& colour = colour_;
    const gpu::UploadAllocation staged = ring_.upload(std::as_bytes(std::span(focusMap.data)));
    sets_.reset();
    const std::uint64_t submission = context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        timestamps_.write(cmd, kBegin, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        gpu::recordImageUpload(cmd, staged.buffer, staged.offset, map, 0);
        timestamps_.write(cmd, kFiltered);
        recordSynthesis(cmd, at, map, colour, blending);
        timestamps_.write(cmd, kSynthesised);
        if (depthOfField) {
            depthOfField_.record(cmd, *depthOfField, map, colour, sets_);
        }
        timestamps_.write(cmd, kPostEffects);
    });
    ring_.endFrame(submission);
    ring_.release(submission);
    lastSynthesisMs_ = timestamps_.elapsedMs(kFiltered, kSynthesised).value_or(0.0);
    lastPostEffectsMs_ = timestamps_.elapsedMs(kSynthesised, kPostEffects).value_or(0.0);
    return gpu::readbackFloat(context_, colour);
}

ImageF GpuRenderer::filterMap(const ImageF& map, std::span<const MapFilter> filters, const ImageF* guide,
                              float guideSigma) {
    requireFocusMap(map);
    const std::span<gpu::Image, 2> maps = scanMaps(map.width, map.height);
    const gpu::UploadAllocation staged = ring_.upload(std::as_bytes(std::span(map.data)));
    std::vector<std::uint16_t> halves;
    if (guide) {
        if (guide->width != map.width || guide->height != map.height || guide->channels < 3) {
            fail(Errc::InvalidArgument, "a guide of ", guide->width, " x ", guide->height, " x ",
                 guide->channels, " for a map of ", map.width, " x ", map.height,
                 " (it needs 3 channels at the map's size)");
        }
        for (int y = 0; y < guide->height; ++y) {
            for (int x = 0; x < guide->width; ++x) {
                const float* p = guide->pixel(x, y);
                for (int c = 0; c < 4; ++c) {
                    halves.push_back(glm::packHalf1x16(c < 3 ? p[c] : 1.0f));
                }
            }
        }
    }
    const gpu::UploadAllocation stagedGuide =
        guide ? ring_.upload(std::as_bytes(std::span(halves))) : gpu::UploadAllocation{};
    sets_.reset();
    int current = 0;
    const std::uint64_t submission = context_.submitAndWait([&](VkCommandBuffer cmd) {
        gpu::recordImageUpload(cmd, staged.buffer, staged.offset, maps[0], 0);
        if (guide) {
            gpu::recordImageUpload(cmd, stagedGuide.buffer, stagedGuide.offset, guide_, 0);
            guide_.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
        }
        current = filters_.record(cmd, filters, maps, 0, map.width, map.height, sets_,
                                  {guide ? &guide_ : nullptr, guideSigma});
    });
    ring_.endFrame(submission);
    ring_.release(submission);
    return gpu::readbackFloat(context_, maps[current]);
}

double GpuRenderer::singleTextureCopyMs() {
    gpu::Image& colour = colour_;
    sets_.reset();
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        colour.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::sampledImage(0, views_, linear_),
                                               gpu::DescriptorWrite::storageImage(1, colour)};
        sh::CopyPush push{};
        push.size = {grid_.width, grid_.height};
        push.nativeSize = {float(grid_.width), float(grid_.height)};
        timestamps_.write(cmd, kBegin, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        dispatchPerTexel(copy_, cmd, copy_.allocateSet(sets_, writes), push, grid_.width, grid_.height);
        timestamps_.write(cmd, kSynthesised);
    });
    return timestamps_.elapsedMs(kBegin, kSynthesised).value_or(0.0);
}

std::span<gpu::Image, 2> GpuRenderer::scanMaps(int width, int height) {
    if (!scanMaps_[0].valid() || scanMaps_[0].width() != std::uint32_t(width) ||
        scanMaps_[0].height() != std::uint32_t(height)) {
        scanMaps_[0] = makeMap(width, height, "lf::GpuRenderer focus map");
        scanMaps_[1] = makeMap(width, height, "lf::GpuRenderer filtered focus map");
        gpu::ImageDesc desc;
        desc.width = std::uint32_t(width);
        desc.height = std::uint32_t(height);
        desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
        desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        desc.name = "lf::GpuRenderer guide colours";
        guide_ = gpu::Image(context_, desc);
    }
    return scanMaps_;
}

gpu::Image GpuRenderer::makeColour() const {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(grid_.width);
    desc.height = std::uint32_t(grid_.height);
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    desc.name = "lf::GpuRenderer novel view";
    return gpu::Image(context_, desc);
}

std::optional<DefocusKernel> GpuRenderer::depthOfFieldKernel(const FocusSettings& settings,
                                                             const FocusRange& range) {
    if (!settings.depthOfField.enabled) {
        return std::nullopt;
    }
    return defocusKernel(settings.depthOfField, range);
}

RenderResult GpuRenderer::render(const NovelView& at, const FocusSettings& settings) {
    validate(settings);
    RenderResult result;
    if (const auto range = configuredRange(settings, grid_)) {
        result.range = *range;
    } else {
        const bool cached = automaticRange_.has_value();
        result.range = automaticRange();
        result.timings.rangeMs = cached ? 0.0 : lastBlockCostMs_;
    }

    if (settings.method != FocusMethod::PerPixel) {
        float focus = settings.fixedFocus;
        if (settings.method == FocusMethod::Global) {
            std::vector<float> disparities(static_cast<std::size_t>(settings.hypotheses));
            for (int k = 0; k < settings.hypotheses; ++k) {
                disparities[std::size_t(k)] = hypothesisDisparity(result.range, k, settings.hypotheses);
            }
            focus = globalFocusFromBlockCosts(blockCosts(at, disparities), disparities);
            result.timings.focusMs = lastBlockCostMs_;
        }
        result.focusMap = ImageF(1, 1, 1, focus);
        result.colour = synthesise(at, result.focusMap, viewBlending(settings),
                                   depthOfFieldKernel(settings, result.range));
        result.timings.synthesisMs = lastSynthesisMs_;
        result.timings.postEffectsMs = lastPostEffectsMs_;
        return result;
    }

    const int mapWidth = (grid_.width + settings.mapDivisor - 1) / settings.mapDivisor;
    const int mapHeight = (grid_.height + settings.mapDivisor - 1) / settings.mapDivisor;
    const std::span<gpu::Image, 2> maps = scanMaps(mapWidth, mapHeight);
    gpu::Image& colour = colour_;

    const std::vector<WeightedView> dispersion =
        dispersionViews(grid_, at.column, at.row, settings.dispersionViews);
    sh::FocusScanUniforms uniforms{};
    uniforms.viewSet = viewSet(dispersion, at);
    const std::array<int, LF_MAX_VIEWS> sides = viewSides(dispersion);
    for (std::size_t v = 0; v < sides.size(); ++v) {
        uniforms.viewSides[v / 4][int(v % 4)] = sides[v];
    }
    uniforms.scan = scanConstants(settings, result.range, grid_.width, grid_.height, int(dispersion.size()));
    scanBlock_.write(std::as_bytes(std::span(&uniforms, 1)));
    const bool yuv = usesYuv(settings.colourDistance);
    scanLevel(yuv, false); // converted views are made before the timed submission
    if (settings.scan == ScanMethod::Pyramid) {
        scanLevel(yuv, true);
        coarseIndices(mapWidth, mapHeight);
    }
    sets_.reset();
    const std::optional<DefocusKernel> depthOfField = depthOfFieldKernel(settings, result.range);

    int current = 0; // index of the map that holds the latest result
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        timestamps_.write(cmd, kBegin, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        recordScan(cmd, settings, maps[0]);
        timestamps_.write(cmd, kScanned);
        current = filters_.record(cmd, settings.filters, maps, current, mapWidth, mapHeight, sets_,
                                  {&guide_, settings.guideSigma});
        timestamps_.write(cmd, kFiltered);
        recordSynthesis(cmd, at, maps[current], colour, viewBlending(settings));
        timestamps_.write(cmd, kSynthesised);
        if (depthOfField) {
            depthOfField_.record(cmd, *depthOfField, maps[current], colour, sets_);
        }
        timestamps_.write(cmd, kPostEffects);
    });
    result.timings.postEffectsMs = timestamps_.elapsedMs(kSynthesised, kPostEffects).value_or(0.0);
    result.timings.focusMs = timestamps_.elapsedMs(kBegin, kScanned).value_or(0.0);
    result.timings.filterMs = timestamps_.elapsedMs(kScanned, kFiltered).value_or(0.0);
    result.timings.synthesisMs = timestamps_.elapsedMs(kFiltered, kSynthesised).value_or(0.0);
    result.colour = gpu::readbackFloat(context_, colour);
    result.focusMap = gpu::readbackFloat(context_, maps[current]);
    return result;
}

gpu::ComputePipeline& GpuRenderer::scanPipeline(int scan, DispersionMetric metric, EdgeSampling edges,
                                                bool occlusion) {
    const std::uint32_t key = std::uint32_t(scan) * 256u + std::uint32_t(metric) * 16u +
                              std::uint32_t(edges) + (occlusion ? 1u << 16 : 0u);
    auto found = scanPipelines_.find(key);
    if (found == scanPipelines_.end()) {
        gpu::ComputePipelineDesc desc;
        desc.spirv = spirv("focus_scan");
        desc.specConstants = {gpu::SpecConstant::fromInt(LF_SPEC_SCAN, scan),
                              gpu::SpecConstant::fromInt(LF_SPEC_METRIC, int(metric)),
                              gpu::SpecConstant::fromInt(LF_SPEC_EDGES, int(edges)),
                              gpu::SpecConstant::fromBool(LF_SPEC_OCCLUSION, occlusion)};
        desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                         {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                         {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                         {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                         {4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
        desc.pushConstantSize = sizeof(sh::FocusScanPush);
        desc.name = "focus_scan";
        found = scanPipelines_.emplace(key, gpu::ComputePipeline(context_, desc)).first;
    }
    return found->second;
}

gpu::Image& GpuRenderer::scanLevel(bool yuv, bool coarse) {
    if (!yuv && !coarse) {
        return views_;
    }
    gpu::Image& level = levels_[yuv ? 1 : 0][coarse ? 1 : 0];
    if (level.valid()) {
        return level;
    }
    const std::uint32_t width = coarse ? std::uint32_t(grid_.width + 1) / 2 : std::uint32_t(grid_.width);
    const std::uint32_t height = coarse ? std::uint32_t(grid_.height + 1) / 2 : std::uint32_t(grid_.height);
    gpu::ImageDesc desc;
    desc.width = width;
    desc.height = height;
    desc.layers = views_.layers();
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    desc.arrayView = true;
    desc.name = coarse ? (yuv ? "lf::GpuRenderer coarse YUV views" : "lf::GpuRenderer coarse views")
                       : "lf::GpuRenderer YUV views";
    level = gpu::Image(context_, desc);

    sh::ViewPreparePush push{};
    push.sourceSize = {grid_.width, grid_.height};
    push.targetSize = {int(width), int(height)};
    push.toYuv = yuv ? 1 : 0;
    push.downsample = coarse ? 1 : 0;
    sets_.reset();
    const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::sampledImage(0, views_, linear_),
                                           gpu::DescriptorWrite::storageImage(1, level)};
    const VkDescriptorSet set = prepare_.allocateSet(sets_, writes);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        level.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        prepare_.dispatch(cmd, set, push, gpu::groupCount(width, LF_SCAN_GROUP),
                          gpu::groupCount(height, LF_SCAN_GROUP), views_.layers());
        level.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    });
    return level;
}

gpu::Image& GpuRenderer::coarseIndices(int mapWidth, int mapHeight) {
    const std::uint32_t width = std::uint32_t(mapWidth + 1) / 2;
    const std::uint32_t height = std::uint32_t(mapHeight + 1) / 2;
    if (!coarseIndices_.valid() || coarseIndices_.width() != width || coarseIndices_.height() != height) {
        coarseIndices_ = makeMap(int(width), int(height), "lf::GpuRenderer pyramid coarse indices");
    }
    return coarseIndices_;
}

void GpuRenderer::recordScan(VkCommandBuffer cmd, const FocusSettings& settings, gpu::Image& map) {
    const bool yuv = usesYuv(settings.colourDistance);
    sh::FocusScanPush push{};
    push.mapSize = {int(map.width()), int(map.height())};
    push.mapToNative = glm::vec2(float(settings.mapDivisor));
    push.levelScale = 1.0f;

    // One pass: `level` sampled, `target` written, `indices` read by the pyramid's refinement.
    auto pass = [&](int scan, gpu::Image& level, gpu::Image& target, gpu::Image& indices,
                    const sh::FocusScanPush& constants) {
        gpu::ComputePipeline& pipeline =
            scanPipeline(scan, settings.dispersion, settings.edges, settings.occlusionDispersion);
        const gpu::DescriptorWrite writes[] = {
            gpu::DescriptorWrite::sampledImage(0, level, linear_),
            gpu::DescriptorWrite::storageBuffer(1, scanBlock_),
            gpu::DescriptorWrite::storageImage(2, target),
            gpu::DescriptorWrite::storageImage(3, indices),
            gpu::DescriptorWrite::storageImage(4, guide_),
        };
        target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        guide_.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        pipeline.dispatch(cmd, pipeline.allocateSet(sets_, writes), constants,
                          gpu::groupCount(std::uint32_t(constants.mapSize.x), LF_SCAN_GROUP),
                          gpu::groupCount(std::uint32_t(constants.mapSize.y), LF_SCAN_GROUP));
    };

    if (settings.scan != ScanMethod::Pyramid) {
        pass(int(settings.scan), scanLevel(yuv, false), map, map, push);
        return;
    }
    gpu::Image& indices = coarseIndices_;
    sh::FocusScanPush coarse = push;
    coarse.mapSize = {int(indices.width()), int(indices.height())};
    coarse.mapToNative = glm::vec2(2.0f * float(settings.mapDivisor));
    coarse.levelScale = 0.5f;
    pass(LF_SCAN_PYRAMID_COARSE, scanLevel(yuv, true), indices, indices, coarse);
    indices.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    pass(LF_SCAN_PYRAMID_REFINE, scanLevel(yuv, false), map, indices, push);
}

} // namespace lf
