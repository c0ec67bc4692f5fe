#include "Node/FocusPass/FocusPass.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Descriptors.hpp"
#include "Node/NodeAsset.hpp"
#include "Render/BlockPattern.hpp"
#include "Render/ColourSpace.hpp"
#include "Render/ScanSettings.hpp"
#include "lf_node_shaders/Shaders.hpp"
#include "lf_shared.h"
#include "temporal_prior.h"

#include <string>
#include <utility>

namespace lf::node {

namespace {

constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
// The keys of the temporal prior's pipelines among the LF_SCAN_* ones: the narrow scan around the prior, then
// the full scan of the texels it left (temporal_prior.h).
constexpr int kPriorScan = 1000;
constexpr int kPriorFallback = 1001;

bool isPrior(int scan) {
    return scan == kPriorScan || scan == kPriorFallback;
}
// Added to a key for the pipeline of an asset with the level-of-detail chain.
constexpr int kLevelsKey = 10000;

gpu::Image makeMap(const gpu::Context& context, int width, int height, const char* name) {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.format = VK_FORMAT_R32_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    desc.name = name;
    return gpu::Image(context, desc);
}

gpu::Image makeGuide(const gpu::Context& context, int width, int height, const char* name) {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    desc.name = name;
    return gpu::Image(context, desc);
}

// Texels a filter chain reads around each texel, in total (median 3 x 3 and SNN: 1; Kuwahara and the weighted
// median 5 x 5: 2).
int filterReach(std::span<const MapFilter> chain) {
    int reach = 0;
    for (const MapFilter filter : chain)
        reach += filter == MapFilter::Kuwahara || filter == MapFilter::WeightedMedian ? 2 : 1;
    return reach;
}

} // namespace

bool FocusMaps::fits(int width, int height, bool pyramid, bool guided, bool listed) const {
    return maps[0].valid() && int(maps[0].width()) >= width && int(maps[0].height()) >= height &&
           coarse.valid() == pyramid && guide.valid() == guided &&
           (!listed || (priorList.valid() && raw.valid() && age.valid()));
}

std::uint64_t FocusMaps::bytes() const {
    std::uint64_t total = 0;
    for (const gpu::Image* map : {&maps[0], &maps[1], &coarse, &raw, &age})
        if (map->valid())
            total += std::uint64_t(map->width()) * map->height() * sizeof(float);
    if (guide.valid())
        total += std::uint64_t(guide.width()) * guide.height() * 4 * sizeof(std::uint16_t);
    if (priorList.valid())
        total += priorList.size();
    return total;
}

const std::vector<gpu::BindingDesc>& FocusPass::bindings() {
    static const std::vector<gpu::BindingDesc> kBindings{
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},  // views
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},          // ProxyRays (storage: node_focus.comp says why)
        {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},           // the map written
        {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},  // per-cell focus maps
        {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},          // view -> slot table
        {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},  // the views' coarse level
        {6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},           // the pyramid's coarse map (read by the refinement)
        {10, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // the previous frame's focus map (temporal prior)
        {11, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // its rays (PriorRays)
        {12, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},          // the guide colours (weighted median)
        {13, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // FocusParams
        {14, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // the prior's fallback list (temporal_prior.h)
        {15, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},          // the unfiltered map (temporal prior, live)
        {16, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // the previous frame's age map (scan turns)
        {17, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},          // the age map written
        {18, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // the previous frame's unfiltered map (scan turns)
    };
    return kBindings;
}

FocusPass::FocusPass(const gpu::Context& context, const FocusSettings& f)
    : context_(&context), settings_(f), linear_(context, gpu::Filter::Linear, "lf::node view sampler"),
      nearest_(context, gpu::Filter::Nearest, "lf::node map sampler"),
      placeholderGuide_(makeGuide(context, 1, 1, "lf::node placeholder guide")),
      placeholderRaw_(makeMap(context, 1, 1, "lf::node placeholder unfiltered map")) {
    // Brute force always: the precomputed and hybrid modes use it; then the live scan's passes.
    std::vector<int> scans{LF_SCAN_BRUTE};
    if (f.scan == ScanMethod::Pyramid) {
        scans.push_back(LF_SCAN_PYRAMID_COARSE);
        scans.push_back(LF_SCAN_PYRAMID_REFINE);
    } else if (f.scan != ScanMethod::BruteForce) {
        scans.push_back(int(f.scan));
    }
    for (const int scan : scans)
        pipelines_.emplace(scan, makePipeline(scan, 0, false));
    gpu::ImageDesc none;
    none.width = 1;
    none.height = 1;
    none.format = VK_FORMAT_R32_SFLOAT;
    none.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    none.name = "lf::node no previous focus map";
    noPrevious_ = gpu::Image(context, none);
    noList_ = gpu::Buffer(context, {LF_NODE_PRIOR_LIST_HEADER_BYTES + sizeof(std::uint32_t),
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryKind::DeviceLocal,
                                    "lf::node no prior fallback list"});
}

gpu::Image& FocusPass::rawTarget(const FocusItem& item) const {
    return item.prior && item.maps->raw.valid() ? item.maps->raw : placeholderRaw_;
}

gpu::Image& FocusPass::ageTarget(const FocusItem& item) const {
    return item.prior && item.maps->age.valid() ? item.maps->age : placeholderRaw_;
}

gpu::Image& FocusPass::previousAges(const FocusItem& item) const {
    return const_cast<gpu::Image&>(item.prior && item.previousAges ? *item.previousAges : noPrevious_);
}

gpu::Image& FocusPass::previousRaw(const FocusItem& item) const {
    return const_cast<gpu::Image&>(item.prior && item.previousRaw ? *item.previousRaw : noPrevious_);
}

int FocusPass::pipelineKey(int scan, bool levels) {
    return scan + (levels ? kLevelsKey : 0);
}

gpu::ComputePipeline FocusPass::makePipeline(int scan, int priorKey, bool levels) const {
    const bool prior = isPrior(priorKey);
    const FocusSettings& f = settings_;
    gpu::ComputePipelineDesc desc;
    // The prior and the level chain are variants of the shader, not specialisation constants
    // (node_focus.comp).
    desc.spirv = shaders::lf_node_shaders::spirv(std::string("node_focus") + (prior ? "_prior" : "") +
                                                 (levels ? "_levels" : ""));
    desc.specConstants = {
        gpu::SpecConstant::fromInt(LF_SPEC_SCAN, scan),
        gpu::SpecConstant::fromInt(LF_SPEC_METRIC, int(f.dispersion)),
        gpu::SpecConstant::fromInt(LF_SPEC_EDGES, int(f.edges)),
        gpu::SpecConstant::fromBool(LF_NODE_SPEC_YUV, usesYuv(f.colourDistance)),
        gpu::SpecConstant::fromBool(LF_SPEC_OCCLUSION, f.occlusionDispersion),
    };
    if (prior)
        desc.specConstants.push_back(gpu::SpecConstant::fromInt(
            LF_NODE_SPEC_PRIOR_PASS,
            priorKey == kPriorFallback ? LF_NODE_PRIOR_PASS_FALLBACK : LF_NODE_PRIOR_PASS_NARROW));
    desc.bindings = bindings();
    desc.name = "lf::node focus " + std::to_string(scan) +
                (priorKey == kPriorScan       ? " around the prior"
                 : priorKey == kPriorFallback ? " where the prior failed"
                                              : "") +
                (levels ? " with view levels" : "");
    return gpu::ComputePipeline(*context_, desc);
}

void FocusPass::preparePipelines(const FocusItem& item) {
    for (const int scan : dispatchScans(item)) {
        const int key = pipelineKey(scan, item.levels);
        if (pipelines_.count(key))
            continue;
        // Where the prior is missing, the fallback dispatch's full scan: the settings' scan, brute force for
        // the pyramid (whose coarse pass would cost a dispatch over every texel).
        const int shaderScan = !isPrior(scan)                          ? scan
                               : settings_.scan == ScanMethod::Pyramid ? LF_SCAN_BRUTE
                                                                       : int(settings_.scan);
        pipelines_.emplace(key, makePipeline(shaderScan, scan, item.levels));
    }
}

bool FocusPass::scansAroundPrior(FocusMode mode) const {
    return scansLive(mode) || mode == FocusMode::Hybrid;
}

const gpu::ComputePipeline& FocusPass::pipeline(int scan) const {
    const auto found = pipelines_.find(scan);
    if (found == pipelines_.end())
        fail(Errc::Internal, "lf::node: no focus pipeline for scan ", scan);
    return found->second;
}

bool FocusPass::scansLive(FocusMode mode) const {
    return mode == FocusMode::Live && settings_.method == FocusMethod::PerPixel;
}

std::vector<int> FocusPass::dispatchScans(const FocusItem& item) const {
    const FocusMode mode = item.mode;
    if (item.prior && scansLive(mode))
        return {kPriorScan, kPriorFallback};
    if (item.prior)
        return {kPriorScan}; // hybrid: the narrow scan around the prior or the precomputed value
    if (!scansLive(mode))
        return {LF_SCAN_BRUTE}; // precomputed, hybrid (its narrow scan) and the fixed focus
    if (settings_.scan == ScanMethod::Pyramid)
        return {LF_SCAN_PYRAMID_COARSE, LF_SCAN_PYRAMID_REFINE};
    return {int(settings_.scan)};
}

shader::FocusParams FocusPass::params(const NodeSettings& settings, FocusMode mode, float blockRadius,
                                      float mapScale, const NodeAsset& asset) const {
    const FocusSettings& f = settings_;
    shader::FocusParams p{};
    p.distanceWeights = distanceWeights(f.colourDistance, f.lumaWeight);
    p.fixedFocus = f.fixedFocus;
    p.blockRadius = blockRadius;
    p.saddleSensitivity = f.saddleSensitivity;
    p.borderThreshold = f.borderThreshold;
    p.borderTolerance = f.borderTolerance;
    p.hypotheses = f.hypotheses;
    p.taps = int(blockTaps(f.block).size());
    p.hybridSteps = settings.hybridSteps;
    p.fixedPointIterations = settings.fixedPointIterations;
    p.focusMode = mode == FocusMode::Live          ? LF_NODE_FOCUS_LIVE
                  : mode == FocusMode::Precomputed ? LF_NODE_FOCUS_PRECOMPUTED
                                                   : LF_NODE_FOCUS_HYBRID;
    p.flags = (f.saddleDetection ? LF_NODE_FLAG_SADDLE : 0) | (f.borderDetection ? LF_NODE_FLAG_BORDER : 0) |
              (f.method == FocusMethod::Blend ? LF_NODE_FLAG_FIXED : 0) |
              (f.subStep ? LF_NODE_FLAG_SUB_STEP : 0) | (needsGuide(f) ? LF_NODE_FLAG_GUIDE : 0) |
              (settings.levelSpacing ? LF_NODE_FLAG_LEVEL_SPACING : 0);
    p.borderCheckCount = f.borderCheckCount;
    p.earlyTerminationSteps = f.earlyTerminationSteps;
    p.cellMapSize = {asset.cellMapWidth(), asset.cellMapHeight()};
    p.gradientStarts = f.gradientStarts;
    p.pyramidRefineSteps = f.pyramidRefineSteps;
    p.occlusionPenalty = f.occlusionPenalty;
    p.tapSigma = f.tapSigma;
    // The filters' reach plus the composite's bilinear read (one texel), plus half a texel of slack.
    p.neededRadius = (float(filterReach(f.filters)) + 1.5f) * mapScale;
    return p;
}

void FocusPass::ensureMaps(FocusMaps& maps, int width, int height, bool prior,
                           std::vector<FocusMaps>& retired) const {
    const bool pyramid = settings_.scan == ScanMethod::Pyramid;
    const bool guided = needsGuide(settings_);
    if (maps.fits(width, height, pyramid, guided, prior))
        return;
    if (maps.maps[0].valid())
        retired.push_back(std::move(maps));
    FocusMaps made;
    for (gpu::Image& map : made.maps)
        map = makeMap(*context_, width, height, "lf::node focus map");
    if (pyramid)
        made.coarse = makeMap(*context_, (width + 1) / 2, (height + 1) / 2, "lf::node pyramid coarse map");
    if (guided)
        made.guide = makeGuide(*context_, width, height, "lf::node guide colours");
    if (prior) {
        made.raw = makeMap(*context_, width, height, "lf::node unfiltered focus map");
        made.age = makeMap(*context_, width, height, "lf::node focus map ages");
    }
    if (prior) // every texel may be listed once
        made.priorList =
            gpu::Buffer(*context_, {LF_NODE_PRIOR_LIST_HEADER_BYTES +
                                        VkDeviceSize(width) * height * sizeof(std::uint32_t),
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    gpu::MemoryKind::DeviceLocal, "lf::node prior fallback list"});
    maps = std::move(made);
}

void FocusPass::writeSets(FocusItem& item, gpu::DescriptorArena& sets) const {
    const std::vector<int> scans = dispatchScans(item);
    const NodeAsset& asset = *item.asset;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        // The pyramid's coarse pass writes the coarse map; every other dispatch writes maps[0] (and the
        // refinement reads the coarse map).
        const bool coarsePass = scans[i] == LF_SCAN_PYRAMID_COARSE;
        const bool refine = scans[i] == LF_SCAN_PYRAMID_REFINE;
        gpu::Image& target = coarsePass ? item.maps->coarse : item.maps->maps[0];
        gpu::Image& coarse = coarsePass || refine ? item.maps->coarse : item.maps->maps[0];
        const ItemBuffers& b = item.buffers;
        const gpu::DescriptorWrite writes[] = {
            gpu::DescriptorWrite::sampledImage(0, asset.views(), linear_),
            gpu::DescriptorWrite::storageBuffer(1, *b.buffer, b.raysOffset, sizeof(shader::ProxyRays)),
            gpu::DescriptorWrite::storageImage(2, target),
            gpu::DescriptorWrite::sampledImage(3, asset.cellMaps(), nearest_),
            gpu::DescriptorWrite::storageBuffer(4, *b.buffer, b.tableOffset, b.tableBytes),
            gpu::DescriptorWrite::sampledImage(5, asset.coarseViews(), linear_),
            gpu::DescriptorWrite::storageImage(6, coarse),
            gpu::DescriptorWrite::sampledImage(10, item.prior ? *item.previousMap : noPrevious_, nearest_),
            gpu::DescriptorWrite::storageBuffer(11, *b.buffer, b.priorOffset, sizeof(shader::PriorRays)),
            // Written only when the chain is guided; otherwise a placeholder of the declared format.
            gpu::DescriptorWrite::storageImage(12, item.maps->guide.valid() ? item.maps->guide
                                                                            : placeholderGuide_),
            gpu::DescriptorWrite::storageBuffer(13, *b.buffer, b.focusParamsOffset,
                                                sizeof(shader::FocusParams)),
            gpu::DescriptorWrite::storageBuffer(14, item.maps->priorList.valid() ? item.maps->priorList
                                                                                 : noList_),
            gpu::DescriptorWrite::storageImage(15, rawTarget(item)),
            gpu::DescriptorWrite::sampledImage(16, previousAges(item), nearest_),
            gpu::DescriptorWrite::storageImage(17, ageTarget(item)),
            gpu::DescriptorWrite::sampledImage(18, previousRaw(item), nearest_),
        };
        item.sets[i] = pipeline(pipelineKey(scans[i], item.levels)).allocateSet(sets, writes);
    }
}

void FocusPass::startPriorList(VkCommandBuffer cmd, const gpu::Buffer& list) const {
    // Empty, with the indirect dispatch's y and z at 1: {groups x, y, z, texels} = {0, 1, 1, 0}. Its last
    // frame's use (two frames ago: the maps alternate with the history) is over first.
    const gpu::DeviceFunctions& vk = context_->vk();
    gpu::bufferBarrier(vk, cmd, list.handle(), kCompute | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                           VK_ACCESS_INDIRECT_COMMAND_READ_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    vk.vkCmdFillBuffer(cmd, list.handle(), 0, LF_NODE_PRIOR_LIST_HEADER_BYTES, 0u);
    vk.vkCmdFillBuffer(cmd, list.handle(), sizeof(std::uint32_t), 2 * sizeof(std::uint32_t), 1u);
    gpu::bufferBarrier(vk, cmd, list.handle(), VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       kCompute, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void FocusPass::finishPriorList(VkCommandBuffer cmd, const gpu::Buffer& list) const {
    // The narrow dispatch's list and group count, read as the fallback's indirect arguments and texels.
    gpu::bufferBarrier(context_->vk(), cmd, list.handle(), kCompute, VK_ACCESS_SHADER_WRITE_BIT,
                       kCompute | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_INDIRECT_COMMAND_READ_BIT);
}

void FocusPass::record(VkCommandBuffer cmd, FocusItem& item,
                       const std::function<void(FocusDispatch)>& dispatched) const {
    const std::vector<int> scans = dispatchScans(item);
    // The previous map was left readable by the fragment stage (the composite); the pass reads it here.
    gpu::Image& previous = const_cast<gpu::Image&>(item.prior ? *item.previousMap : noPrevious_);
    previous.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    for (gpu::Image* read : {&previousAges(item), &previousRaw(item)})
        read->transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const bool coarsePass = scans[i] == LF_SCAN_PYRAMID_COARSE;
        const bool refine = scans[i] == LF_SCAN_PYRAMID_REFINE;
        gpu::Image& target = coarsePass ? item.maps->coarse : item.maps->maps[0];
        target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        gpu::Image& guide = item.maps->guide.valid() ? item.maps->guide : placeholderGuide_;
        guide.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        rawTarget(item).transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        ageTarget(item).transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        if (refine)
            item.maps->coarse.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
        // The coarse pass covers the map with texels of twice the size.
        const int width = coarsePass ? (item.mapWidth + 1) / 2 : item.mapWidth;
        const int height = coarsePass ? (item.mapHeight + 1) / 2 : item.mapHeight;
        const gpu::ComputePipeline& scan = pipeline(pipelineKey(scans[i], item.levels));
        if (scans[i] == kPriorScan && scans.size() > 1)
            startPriorList(cmd, item.maps->priorList);
        if (scans[i] == kPriorFallback) {
            finishPriorList(cmd, item.maps->priorList);
            scan.dispatchIndirect(cmd, item.sets[i], std::span<const std::byte>{},
                                  item.maps->priorList.handle(), 0);
        } else {
            const int stride = LF_NODE_FOCUS_ROW_STRIDE(width, scans[i] == kPriorScan);
            scan.dispatch(cmd, item.sets[i], std::span<const std::byte>{},
                          gpu::groupCount(std::uint32_t(stride * height), LF_NODE_FOCUS_GROUP), 1);
        }
        // The prior's time (PassTimes::priorMs) is both its dispatches: the narrow scan and the fallback.
        if (dispatched)
            dispatched(coarsePass                   ? FocusDispatch::PyramidCoarse
                       : scans[i] == kPriorFallback ? FocusDispatch::PriorFallback
                       : isPrior(scans[i])          ? FocusDispatch::AroundPrior
                                                    : FocusDispatch::Scan);
    }
}

} // namespace lf::node
