#include "Node/LightFieldNode.hpp"

#include "Core/Error.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Descriptors.hpp"
#include "Node/ViewSelection.hpp"
#include "Render/BlockPattern.hpp"
#include "Render/ColourSpace.hpp"
#include "lf_node_shaders/Shaders.hpp"
#include "lf_shared.h"
#include "node_shared.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lf::node {

namespace {

namespace sh = lf::node::shader;

constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags kFragment = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
constexpr VkDescriptorType kStorageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr VkDescriptorType kStorageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

const std::vector<gpu::BindingDesc> kFocusBindings{{0, kSampled},     {1, kUniform},       {2, kStorageImage},
                                                   {3, kSampled},     {4, kStorageBuffer}, {5, kSampled},
                                                   {6, kStorageImage}};
const std::vector<gpu::BindingDesc> kCompositeBindings{
    {0, kSampled}, {1, kUniform}, {2, kSampled}, {3, kStorageBuffer}};

gpu::ComputePipeline makeCompute(const gpu::Context& context, std::span<const std::uint32_t> spirv,
                                 const std::vector<gpu::BindingDesc>& bindings, std::uint32_t pushSize,
                                 const std::string& name, std::vector<gpu::SpecConstant> specConstants = {}) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = spirv;
    desc.specConstants = std::move(specConstants);
    desc.bindings = bindings;
    desc.pushConstantSize = pushSize;
    desc.maxSets = 1; // sets come from each frame's own pools
    desc.name = name;
    return gpu::ComputePipeline(context, desc);
}

VkDeviceSize roundUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

ScreenRect viewportOf(const ViewTarget& view) {
    if (view.viewport.extent.width == 0 || view.viewport.extent.height == 0)
        return {0, 0, int(view.extent.width), int(view.extent.height)};
    return {view.viewport.offset.x, view.viewport.offset.y, int(view.viewport.extent.width),
            int(view.viewport.extent.height)};
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

} // namespace

// Everything one execute uses of its own; recycled once the host completes that frame.
struct LightFieldNode::FrameArena {
    std::size_t slots = 0;        // prepared items it has room for
    int filterPasses = 0;         // filter sets per item
    gpu::Buffer uniforms;         // per prepared item: its NodeFrame, then its view -> slot table
    VkDeviceSize stride = 0;      // NodeFrame, aligned
    VkDeviceSize tableStride = 0; // slot table, aligned
    VkDeviceSize used = 0;
    gpu::DescriptorAllocator focusSets;  // two per item (the pyramid's passes)
    gpu::DescriptorAllocator filterSets; // every filter has the same layout
    gpu::DescriptorAllocator compositeSets;
    std::vector<gpu::Framebuffer> framebuffers;
    std::vector<std::shared_ptr<const NodeAsset>> assets; // kept alive while the GPU reads them
};

// One instance seen by one camera, ready to record.
struct LightFieldNode::Prepared {
    Instance* instance = nullptr;
    FocusMaps* maps = nullptr;
    sh::NodeFrame frame{};
    ScreenRect rect;
    int mapWidth = 0;
    int mapHeight = 0;
    VkDeviceSize uniformOffset = 0;
    VkDeviceSize tableOffset = 0;
    VkDeviceSize tableBytes = 0;
    VkDescriptorSet compositeSet = VK_NULL_HANDLE;
};

NodeRequirements LightFieldNode::requirements() {
    NodeRequirements requirements;
    requirements.apiVersion = gpu::deviceRequirements().apiVersion;
    return requirements;
}

LightFieldNode::LightFieldNode(const gpu::HostVulkan& host, gpu::LogCallback log, NodeSettings settings)
    : context_(std::make_unique<gpu::Context>(host, std::move(log))) {
    setSettings(settings);
    linear_ = gpu::Sampler(*context_, gpu::Filter::Linear, "lf::node view sampler");
    nearest_ = gpu::Sampler(*context_, gpu::Filter::Nearest, "lf::node map sampler");
}

LightFieldNode::~LightFieldNode() {
    instances_.clear();
    arenasInFlight_.clear();
    freeArenas_.clear();
    retired_.clear();
}

void LightFieldNode::setSettings(const NodeSettings& settings) {
    validate(settings.focus);
    if (settings.hybridSteps < 1 || settings.hybridSteps > 16)
        fail(Errc::InvalidArgument, "node settings: hybridSteps must be 1..16, got ", settings.hybridSteps);
    if (settings.fixedPointIterations < 1 || settings.fixedPointIterations > 16)
        fail(Errc::InvalidArgument, "node settings: fixedPointIterations must be 1..16, got ",
             settings.fixedPointIterations);
    // The live scan is the renderer's optimised pipeline along each ray (every scan, metric, colour distance,
    // edge mode, block, saddle/border and filter chain). What has no meaning per ray, or is set elsewhere in
    // the node, is refused with the place to set it; nothing is silently ignored.
    const FocusSettings& f = settings.focus;
    if (f.dispersionViews != 4)
        fail(Errc::InvalidArgument,
             "node settings: the node measures dispersion over the 4 nearest views of each ray, got ",
             f.dispersionViews);
    if (f.method == FocusMethod::Global)
        fail(Errc::InvalidArgument,
             "node settings: the best single focus (method global) is a whole-image choice of the renderer; "
             "the node's live focus is per pixel or fixed (method blend)");
    if (f.depthOfField.enabled)
        fail(Errc::InvalidArgument,
             "node settings: depth of field is not applied by the node: it writes depth from the focus, so "
             "apply the host's depth-of-field pass to its output");
    if (f.mapDivisor != 1)
        fail(Errc::InvalidArgument,
             "node settings: the focus map's resolution is per instance (InstanceDesc::mapScale), got "
             "mapDivisor ",
             f.mapDivisor);
    if (f.range || f.autoRange)
        fail(Errc::InvalidArgument,
             "node settings: the focus range is the asset's (AssetOptions::range when it is created)");
    if (pipelinesBuilt_)
        buildFocusPipelines(f); // before the settings change: a failure leaves the node as it was
    settings_ = settings;
}

void LightFieldNode::buildFocusPipelines(const FocusSettings& f) {
    std::vector<int> scans{LF_SCAN_BRUTE};
    if (f.scan == ScanMethod::Pyramid) {
        scans.push_back(LF_SCAN_PYRAMID_COARSE);
        scans.push_back(LF_SCAN_PYRAMID_REFINE);
    } else if (f.scan != ScanMethod::BruteForce) {
        scans.push_back(int(f.scan));
    }
    std::map<int, gpu::ComputePipeline> pipelines;
    for (const int scan : scans) {
        std::vector<gpu::SpecConstant> constants{
            gpu::SpecConstant::fromInt(LF_SPEC_SCAN, scan),
            gpu::SpecConstant::fromInt(LF_SPEC_METRIC, int(f.dispersion)),
            gpu::SpecConstant::fromInt(LF_SPEC_EDGES, int(f.edges)),
            gpu::SpecConstant::fromBool(LF_NODE_SPEC_YUV, usesYuv(f.colourDistance)),
        };
        pipelines.emplace(scan, makeCompute(*context_, shaders::lf_node_shaders::spirv("node_focus"),
                                            kFocusBindings, 0, "lf::node focus " + std::to_string(scan),
                                            std::move(constants)));
    }
    if (!filters_)
        filters_ = std::make_unique<GpuMapFilters>(*context_);
    // Frames in flight may still run the old pipelines, and frame arenas hold sets of their layouts.
    for (auto& [scan, pipeline] : focus_)
        retired_.retire(lastFrame_, std::move(pipeline));
    for (auto& [frame, arena] : arenasInFlight_)
        retired_.retire(frame, std::move(arena));
    arenasInFlight_.clear();
    freeArenas_.clear();
    focus_ = std::move(pipelines);
    pipelinesBuilt_ = true;
}

gpu::ComputePipeline& LightFieldNode::focusPipeline(int scan) {
    const auto found = focus_.find(scan);
    if (found == focus_.end())
        fail(Errc::Internal, "lf::node: no focus pipeline for scan ", scan);
    return found->second;
}

std::vector<ResourceDecl> LightFieldNode::reflect() const {
    ResourceDecl colour;
    colour.name = "colour";
    colour.kind = ResourceKind::ColourTarget;
    colour.access = ResourceAccess::ReadWrite; // blended at the proxy's faded edges
    colour.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    colour.accessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    colour.maxCount = 2;
    ResourceDecl depth;
    depth.name = "depth";
    depth.kind = ResourceKind::DepthTarget;
    depth.access = ResourceAccess::ReadWrite; // tested against the host's geometry, written from the focus
    depth.layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.stages = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    depth.accessMask =
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    depth.maxCount = 2;
    ResourceDecl camera;
    camera.name = "camera";
    camera.kind = ResourceKind::CameraData; // view and projection matrices, passed by value in ViewTarget
    camera.access = ResourceAccess::Read;
    camera.maxCount = 2;
    if (compiled()) {
        colour.format = compiled_.colourFormat;
        depth.format = compiled_.depthFormat;
    }
    return {colour, depth, camera};
}

void LightFieldNode::compile(const CompileDesc& desc) {
    if (gpu::aspectOf(desc.colourFormat) != VK_IMAGE_ASPECT_COLOR_BIT ||
        desc.colourFormat == VK_FORMAT_UNDEFINED)
        fail(Errc::InvalidArgument, "compile: colour format ", int(desc.colourFormat),
             " is not a colour format");
    if ((gpu::aspectOf(desc.depthFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) == 0)
        fail(Errc::InvalidArgument, "compile: depth format ", int(desc.depthFormat),
             " is not a depth format");
    if (!context_->formatSupports(desc.colourFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
        fail(Errc::Unsupported, "compile: colour format ", int(desc.colourFormat),
             " cannot be blended into on ", context_->deviceName());
    if (!context_->formatSupports(desc.depthFormat, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        fail(Errc::Unsupported, "compile: depth format ", int(desc.depthFormat),
             " is not a depth attachment on ", context_->deviceName());
    if (!pipelinesBuilt_)
        buildFocusPipelines(settings_.focus);
    gpu::RenderPass renderPass(
        *context_, gpu::RenderPassDesc::drawOver(desc.colourFormat, desc.depthFormat, "lf::node composite"));
    gpu::GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.vertexSpirv = shaders::lf_node_shaders::spirv("node_composite_vs");
    pipelineDesc.fragmentSpirv = shaders::lf_node_shaders::spirv("node_composite_fs");
    pipelineDesc.sets = {kCompositeBindings};
    pipelineDesc.renderPass = &renderPass;
    pipelineDesc.depthTest = true;
    pipelineDesc.depthWrite = true;
    pipelineDesc.depthCompare =
        desc.depth == DepthConvention::Standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER;
    pipelineDesc.alphaBlend = true;
    pipelineDesc.name = "lf::node composite";
    gpu::GraphicsPipeline composite(*context_, pipelineDesc);
    // A recompile may happen while frames that use the old pipeline are in flight.
    if (composite_.valid()) {
        retired_.retire(lastFrame_, std::move(composite_));
        retired_.retire(lastFrame_, std::move(renderPass_));
    }
    // Frame arenas hold descriptor pools of the old layouts: they are not recycled across a compile.
    for (auto& [frame, arena] : arenasInFlight_)
        retired_.retire(frame, std::move(arena));
    arenasInFlight_.clear();
    freeArenas_.clear();
    renderPass_ = std::move(renderPass);
    composite_ = std::move(composite);
    compiled_ = desc;
}

std::shared_ptr<NodeAsset> LightFieldNode::createAsset(std::shared_ptr<AssetSource> source,
                                                       const AssetOptions& options) {
    return std::make_shared<NodeAsset>(*context_, std::move(source), options);
}

std::shared_ptr<NodeAsset> LightFieldNode::createAsset(AssetSource& source, const AssetOptions& options) {
    return createAsset(std::shared_ptr<AssetSource>(&source, [](AssetSource*) {}), options);
}

void LightFieldNode::validateInstance(const InstanceDesc& desc) const {
    if (!desc.asset)
        fail(Errc::InvalidArgument, "instance: no asset");
    if ((desc.focus == FocusMode::Precomputed || desc.focus == FocusMode::Hybrid) &&
        !desc.asset->hasCellMaps())
        fail(Errc::InvalidArgument, "instance: focus mode ",
             desc.focus == FocusMode::Precomputed ? "precomputed" : "hybrid",
             " needs an asset with cell focus maps; '", desc.asset->name(), "' has none");
    if (!(desc.mapScale >= 1.0f && desc.mapScale <= 16.0f))
        fail(Errc::InvalidArgument, "instance: mapScale must be 1..16 target px per focus-map texel, got ",
             desc.mapScale);
    if (!(desc.edges.marginCells >= 0.0f) || !(desc.edges.fadeCells >= 0.0f) ||
        !(desc.edges.viewFadePixels >= 0.0f))
        fail(Errc::InvalidArgument, "instance: edge margin, fade and view fade must be >= 0");
    if (!(desc.boxDepth >= 0.0f))
        fail(Errc::InvalidArgument, "instance: boxDepth must be >= 0, got ", desc.boxDepth);
    if (!finite(desc.model))
        fail(Errc::InvalidArgument, "instance: the model matrix has a value that is not finite");
}

InstanceId LightFieldNode::createInstance(const InstanceDesc& desc) {
    validateInstance(desc);
    const InstanceId id = nextInstance_++;
    instances_.emplace(id, Instance{desc, {}, {}});
    return id;
}

LightFieldNode::Instance& LightFieldNode::instance(InstanceId id) {
    const auto found = instances_.find(id);
    if (found == instances_.end())
        fail(Errc::InvalidArgument, "no instance ", id, " in this node");
    return found->second;
}

const LightFieldNode::Instance& LightFieldNode::instance(InstanceId id) const {
    const auto found = instances_.find(id);
    if (found == instances_.end())
        fail(Errc::InvalidArgument, "no instance ", id, " in this node");
    return found->second;
}

void LightFieldNode::updateInstance(InstanceId id, const InstanceDesc& desc) {
    Instance& target = instance(id);
    validateInstance(desc);
    target.desc = desc;
}

void LightFieldNode::destroyInstance(InstanceId id, std::uint64_t frame) {
    Instance& target = instance(id);
    retired_.retire(frame, std::move(target));
    instances_.erase(id);
}

InstanceMemory LightFieldNode::instanceMemory(InstanceId id) const {
    InstanceMemory memory;
    for (const FocusMaps& maps : instance(id).perView)
        for (const gpu::Image* map : {&maps.maps[0], &maps.maps[1], &maps.coarse})
            if (map->valid())
                memory.focusMaps += std::uint64_t(map->width()) * map->height() * sizeof(float);
    return memory;
}

LightFieldNode::FocusMaps& LightFieldNode::mapsFor(Instance& inst, std::size_t view, int width, int height,
                                                   std::uint64_t frame) {
    if (inst.perView.size() <= view)
        inst.perView.resize(view + 1);
    FocusMaps& maps = inst.perView[view];
    const bool pyramid = settings_.focus.scan == ScanMethod::Pyramid;
    if (maps.maps[0].valid() && int(maps.maps[0].width()) >= width && int(maps.maps[0].height()) >= height &&
        maps.coarse.valid() == pyramid)
        return maps;
    if (maps.maps[0].valid())
        retired_.retire(frame, std::move(maps));
    const auto makeMap = [&](int w, int h, const char* name) {
        gpu::ImageDesc desc;
        desc.width = std::uint32_t(w);
        desc.height = std::uint32_t(h);
        desc.format = VK_FORMAT_R32_SFLOAT;
        desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        desc.name = name;
        return gpu::Image(*context_, desc);
    };
    for (gpu::Image& map : maps.maps)
        map = makeMap(width, height, "lf::node focus map");
    maps.coarse =
        pyramid ? makeMap((width + 1) / 2, (height + 1) / 2, "lf::node pyramid coarse map") : gpu::Image{};
    return maps;
}

void LightFieldNode::requireViews(const ExecuteContext& ctx, Instance& inst, std::size_t viewIndex,
                                  Prepared& p) {
    NodeAsset& asset = *inst.desc.asset;
    const GridMetadata& grid = asset.grid();
    const ViewTarget& view = ctx.views[viewIndex];
    const ScreenRect viewport = viewportOf(view);
    const glm::mat4 modelView = view.camera.view * inst.desc.model;
    const std::vector<int> needed =
        viewsForRect(grid, p.frame.clipToAsset, glm::vec3(p.frame.camera), p.rect, viewport);
    asset.beginFrame(ctx.frame, ctx.completedFrame);
    const std::uint64_t uploadsBefore = asset.residency().uploads;
    asset.require(ctx.commandBuffer, needed);
    frameViews_.needed += int(needed.size());
    frameViews_.uploaded += int(asset.residency().uploads - uploadsBefore);

    // The next frame's views at constant camera motion, to be decoded ahead.
    if (inst.previousModelView.size() <= viewIndex)
        inst.previousModelView.resize(viewIndex + 1);
    if (const std::optional<glm::mat4>& previous = inst.previousModelView[viewIndex]) {
        const glm::mat4 nextModelView = extrapolateView(*previous, modelView);
        const glm::mat4 nextAssetToClip = view.camera.projection * nextModelView;
        const glm::vec4 nextCamera = glm::inverse(nextModelView) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        const float boxDepth = p.frame.range.w;
        const std::vector<glm::vec3> corners =
            proxyCorners(grid, inst.desc.proxy == ProxyKind::Box, inst.desc.edges.marginCells, boxDepth);
        const ScreenRect nextRect = screenRect(corners, nextAssetToClip, viewport);
        if (!nextRect.empty()) {
            const std::vector<int> next =
                viewsNotIn(viewsForRect(grid, glm::inverse(nextAssetToClip),
                                        glm::vec3(nextCamera) / nextCamera.w, nextRect, viewport),
                           needed);
            asset.prefetch(next);
            frameViews_.prefetched += int(next.size());
        }
    }
    inst.previousModelView[viewIndex] = modelView;
}

std::optional<LightFieldNode::Prepared> LightFieldNode::prepare(const ExecuteContext& ctx, Instance& inst,
                                                                std::size_t viewIndex) {
    const ViewTarget& view = ctx.views[viewIndex];
    const std::uint64_t frame = ctx.frame;
    const InstanceDesc& desc = inst.desc;
    const NodeAsset& asset = *desc.asset;
    const GridMetadata& grid = asset.grid();
    const FocusRange& range = asset.range();
    const ScreenRect viewport = viewportOf(view);
    const glm::mat4 modelView = view.camera.view * desc.model;
    const glm::mat4 assetToClip = view.camera.projection * modelView;
    const float boxDepth = desc.boxDepth > 0.0f ? desc.boxDepth : float(grid.depthFromDisparity(range.min));
    const bool box = desc.proxy == ProxyKind::Box;
    const std::vector<glm::vec3> corners = proxyCorners(grid, box, desc.edges.marginCells, boxDepth);
    const ScreenRect rect = screenRect(corners, assetToClip, viewport);
    if (rect.empty())
        return std::nullopt;

    Prepared p;
    p.instance = &inst;
    p.rect = rect;
    const float scale = desc.mapScale;
    p.mapWidth = int(std::ceil(float(rect.width) / scale));
    p.mapHeight = int(std::ceil(float(rect.height) / scale));
    const int maxWidth = int(std::ceil(float(viewport.width) / scale));
    const int maxHeight = int(std::ceil(float(viewport.height) / scale));
    p.maps =
        &mapsFor(inst, viewIndex, std::max(p.mapWidth, maxWidth), std::max(p.mapHeight, maxHeight), frame);

    const double fx = grid.focalLengthX();
    const glm::vec4 camera = glm::inverse(modelView) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const float hostFocal = view.camera.projection[0][0] * 0.5f * float(viewport.width);
    const float radius = blockRadiusFor(settings_.focus, grid.width, grid.height) * hostFocal / float(fx);
    const FocusSettings& focus = settings_.focus;

    sh::NodeFrame& f = p.frame;
    f.clipToAsset = glm::inverse(assetToClip);
    f.assetToClip = assetToClip;
    f.camera = glm::vec4(glm::vec3(camera) / camera.w, 1.0f);
    f.viewport = glm::vec4(viewport.x, viewport.y, viewport.width, viewport.height);
    f.rect = glm::vec4(rect.x, rect.y, rect.width, rect.height);
    f.grid = glm::vec4(grid.columns, grid.rows, grid.width, grid.height);
    f.spacing = glm::vec4(grid.spacingX, grid.spacingY, fx, grid.d0);
    f.range = glm::vec4(range.min, range.max, grid.rowRatio(), boxDepth);
    f.edge = glm::vec4(desc.edges.marginCells, desc.edges.fadeCells, desc.edges.viewFadePixels, scale);
    f.scan = glm::vec4(radius, focus.saddleSensitivity, focus.borderThreshold, focus.borderTolerance);
    f.distance = glm::vec4(distanceWeights(focus.colourDistance, focus.lumaWeight), focus.fixedFocus);
    f.counts = glm::ivec4(focus.hypotheses, int(blockTaps(focus.block).size()), settings_.hybridSteps,
                          settings_.fixedPointIterations);
    f.mode = glm::ivec4(box ? LF_NODE_PROXY_BOX : LF_NODE_PROXY_WINDOW,
                        desc.focus == FocusMode::Live          ? LF_NODE_FOCUS_LIVE
                        : desc.focus == FocusMode::Precomputed ? LF_NODE_FOCUS_PRECOMPUTED
                                                               : LF_NODE_FOCUS_HYBRID,
                        (focus.saddleDetection ? LF_NODE_FLAG_SADDLE : 0) |
                            (focus.borderDetection ? LF_NODE_FLAG_BORDER : 0) |
                            (focus.method == FocusMethod::Blend ? LF_NODE_FLAG_FIXED : 0),
                        focus.borderCheckCount);
    f.map = glm::ivec4(p.mapWidth, p.mapHeight, asset.cellMapWidth(), asset.cellMapHeight());
    f.scanSteps = glm::ivec4(focus.earlyTerminationSteps, focus.gradientStarts, focus.pyramidRefineSteps,
                             int(focus.edges));
    requireViews(ctx, inst, viewIndex, p);
    return p;
}

void LightFieldNode::recordFocus(VkCommandBuffer cmd, FrameArena& arena, Prepared& p) {
    const NodeAsset& asset = *p.instance->desc.asset;
    p.uniformOffset = arena.used;
    arena.uniforms.write(std::as_bytes(std::span(&p.frame, 1)), arena.used);
    arena.used += arena.stride;
    // This item's snapshot of the asset's view -> slot table: a later item of the same frame may move views.
    const std::span<const std::int32_t> table = asset.slotTable();
    p.tableOffset = arena.used;
    p.tableBytes = table.size_bytes();
    arena.uniforms.write(std::as_bytes(table), arena.used);
    arena.used += arena.tableStride;

    // One focus dispatch writing `target` (and, for the pyramid's refinement, reading `coarse`).
    gpu::Image* maps = p.maps->maps;
    const auto dispatchFocus = [&](int scan, gpu::Image& target, gpu::Image& coarse, int width, int height) {
        target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
        if (&coarse != &target)
            coarse.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
        const gpu::DescriptorWrite writes[] = {
            gpu::DescriptorWrite::sampledImage(0, asset.views(), linear_),
            gpu::DescriptorWrite::uniformBuffer(1, arena.uniforms, p.uniformOffset, sizeof(sh::NodeFrame)),
            gpu::DescriptorWrite::storageImage(2, target),
            gpu::DescriptorWrite::sampledImage(3, asset.cellMaps(), nearest_),
            gpu::DescriptorWrite::storageBuffer(4, arena.uniforms, p.tableOffset, p.tableBytes),
            gpu::DescriptorWrite::sampledImage(5, asset.coarseViews(), linear_),
            gpu::DescriptorWrite::storageImage(6, coarse),
        };
        gpu::ComputePipeline& pipeline = focusPipeline(scan);
        const VkDescriptorSet set = arena.focusSets.allocate();
        pipeline.writeSet(set, writes);
        pipeline.dispatch(cmd, set, std::span<const std::byte>{},
                          gpu::groupCount(std::uint32_t(width), LF_NODE_GROUP),
                          gpu::groupCount(std::uint32_t(height), LF_NODE_GROUP));
    };
    const FocusSettings& focus = settings_.focus;
    const bool live = p.instance->desc.focus == FocusMode::Live;
    const bool scanned = live && focus.method == FocusMethod::PerPixel;
    if (scanned && focus.scan == ScanMethod::Pyramid) {
        gpu::Image& coarse = p.maps->coarse;
        dispatchFocus(LF_SCAN_PYRAMID_COARSE, coarse, coarse, (p.mapWidth + 1) / 2, (p.mapHeight + 1) / 2);
        dispatchFocus(LF_SCAN_PYRAMID_REFINE, maps[0], coarse, p.mapWidth, p.mapHeight);
    } else {
        dispatchFocus(scanned ? int(focus.scan) : LF_SCAN_BRUTE, maps[0], maps[0], p.mapWidth, p.mapHeight);
    }

    // The precomputed maps were filtered when they were made, and a fixed focus needs none; a live or
    // hybrid scan is filtered here with the settings' chain.
    const bool filtered = p.instance->desc.focus == FocusMode::Hybrid || scanned;
    const int current = filtered ? filters_->record(cmd, focus.filters, p.maps->maps, 0, p.mapWidth,
                                                    p.mapHeight, arena.filterSets)
                                 : 0;
    maps[current].transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kFragment,
                             VK_ACCESS_SHADER_READ_BIT);

    const gpu::DescriptorWrite compositeWrites[] = {
        gpu::DescriptorWrite::sampledImage(0, asset.views(), linear_),
        gpu::DescriptorWrite::uniformBuffer(1, arena.uniforms, p.uniformOffset, sizeof(sh::NodeFrame)),
        gpu::DescriptorWrite::sampledImage(2, maps[current], nearest_),
        gpu::DescriptorWrite::storageBuffer(3, arena.uniforms, p.tableOffset, p.tableBytes),
    };
    p.compositeSet = arena.compositeSets.allocate();
    gpu::writeDescriptorSet(*context_, p.compositeSet, compositeWrites);
}

void LightFieldNode::recordComposite(VkCommandBuffer cmd, FrameArena& arena, const ViewTarget& view,
                                     std::span<Prepared> prepared) {
    const VkImageView attachments[] = {view.colour, view.depth};
    gpu::Framebuffer framebuffer(*context_, renderPass_, attachments, view.extent.width, view.extent.height);
    const ScreenRect viewport = viewportOf(view);
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = renderPass_.handle();
    begin.framebuffer = framebuffer.handle();
    begin.renderArea = {{viewport.x, viewport.y},
                        {std::uint32_t(viewport.width), std::uint32_t(viewport.height)}};
    const gpu::DeviceFunctions& vk = context_->vk();
    vk.vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport vp{
        float(viewport.x), float(viewport.y), float(viewport.width), float(viewport.height), 0.0f, 1.0f};
    for (const Prepared& p : prepared) {
        const VkRect2D scissor{{p.rect.x, p.rect.y},
                               {std::uint32_t(p.rect.width), std::uint32_t(p.rect.height)}};
        composite_.draw(cmd, p.compositeSet, std::span<const std::byte>{}, vp, scissor, 3);
    }
    vk.vkCmdEndRenderPass(cmd);
    arena.framebuffers.push_back(std::move(framebuffer));
}

std::unique_ptr<LightFieldNode::FrameArena> LightFieldNode::takeArena(std::size_t slots, int maxViews,
                                                                      std::uint64_t completedFrame) {
    while (!arenasInFlight_.empty() && arenasInFlight_.front().first <= completedFrame) {
        std::unique_ptr<FrameArena> done = std::move(arenasInFlight_.front().second);
        arenasInFlight_.pop_front();
        done->framebuffers.clear(); // over the host's views of that frame
        done->assets.clear();
        freeArenas_.push_back(std::move(done));
    }
    const VkDeviceSize alignment = std::max(context_->limits().minUniformBufferOffsetAlignment,
                                            context_->limits().minStorageBufferOffsetAlignment);
    const VkDeviceSize tableStride = roundUp(VkDeviceSize(maxViews) * sizeof(std::int32_t), alignment);
    const int filterPasses = std::max(1, int(settings_.focus.filters.size()));
    for (auto it = freeArenas_.begin(); it != freeArenas_.end(); ++it) {
        FrameArena& candidate = **it;
        if (candidate.slots >= slots && candidate.tableStride >= tableStride &&
            candidate.filterPasses >= filterPasses) {
            std::unique_ptr<FrameArena> arena = std::move(*it);
            freeArenas_.erase(it);
            arena->used = 0;
            arena->focusSets.reset();
            arena->filterSets.reset();
            arena->compositeSets.reset();
            return arena;
        }
    }
    freeArenas_.clear(); // too small for this frame's instances: replaced
    auto arena = std::make_unique<FrameArena>();
    arena->slots = slots;
    arena->filterPasses = filterPasses;
    arena->stride = roundUp(sizeof(sh::NodeFrame), alignment);
    arena->tableStride = tableStride;
    arena->uniforms =
        gpu::Buffer(*context_, {(arena->stride + arena->tableStride) * slots,
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                gpu::MemoryKind::Upload, "lf::node frame uniforms"});
    const auto sets = std::uint32_t(slots);
    arena->focusSets = gpu::DescriptorAllocator(*context_, focusPipeline(LF_SCAN_BRUTE).setLayout(),
                                                kFocusBindings, 2 * sets);
    arena->filterSets = gpu::DescriptorAllocator(*context_, filters_->setLayout(), GpuMapFilters::bindings(),
                                                 sets * std::uint32_t(filterPasses));
    arena->compositeSets =
        gpu::DescriptorAllocator(*context_, composite_.setLayout(), kCompositeBindings, sets);
    return arena;
}

void LightFieldNode::execute(const ExecuteContext& ctx) {
    if (!compiled())
        fail(Errc::InvalidArgument,
             "execute: the node is not compiled (call compile with the targets' formats first)");
    if (ctx.commandBuffer == VK_NULL_HANDLE)
        fail(Errc::InvalidArgument, "execute: no command buffer");
    if (ctx.views.empty() || ctx.views.size() > 2)
        fail(Errc::InvalidArgument, "execute: 1 or 2 cameras, got ", ctx.views.size());
    if (ctx.completedFrame >= ctx.frame && ctx.frame != 0)
        fail(Errc::InvalidArgument, "execute: completed frame ", ctx.completedFrame,
             " is not before the frame being recorded ", ctx.frame);
    for (std::size_t v = 0; v < ctx.views.size(); ++v) {
        const ViewTarget& view = ctx.views[v];
        if (view.colour == VK_NULL_HANDLE || view.depth == VK_NULL_HANDLE)
            fail(Errc::InvalidArgument, "execute: camera ", v, " has no ",
                 view.colour == VK_NULL_HANDLE ? "colour" : "depth",
                 " target (both are declared by reflect)");
        if (view.extent.width == 0 || view.extent.height == 0)
            fail(Errc::InvalidArgument, "execute: camera ", v, " has an empty target extent");
        const ScreenRect viewport = viewportOf(view);
        if (viewport.x < 0 || viewport.y < 0 || viewport.x + viewport.width > int(view.extent.width) ||
            viewport.y + viewport.height > int(view.extent.height))
            fail(Errc::InvalidArgument, "execute: camera ", v, " viewport lies outside its targets");
        if (!finite(view.camera.view) || !finite(view.camera.projection))
            fail(Errc::InvalidArgument, "execute: camera ", v, " has a matrix value that is not finite");
    }
    retired_.collect(ctx.completedFrame);

    const std::size_t slots = std::max<std::size_t>(1, instances_.size() * ctx.views.size());
    int maxViews = 1;
    for (const auto& [id, inst] : instances_)
        maxViews = std::max(maxViews, inst.desc.asset->grid().viewCount());
    std::unique_ptr<FrameArena> arenaPointer = takeArena(slots, maxViews, ctx.completedFrame);
    FrameArena& arena = *arenaPointer;
    frameViews_ = {};

    for (std::size_t v = 0; v < ctx.views.size(); ++v) {
        std::vector<Prepared> prepared;
        for (auto& [id, inst] : instances_) {
            if (std::optional<Prepared> p = prepare(ctx, inst, v)) {
                recordFocus(ctx.commandBuffer, arena, *p);
                arena.assets.push_back(inst.desc.asset);
                prepared.push_back(*p);
            }
        }
        recordComposite(ctx.commandBuffer, arena, ctx.views[v], prepared);
    }
    arenasInFlight_.emplace_back(ctx.frame, std::move(arenaPointer));
    lastFrame_ = ctx.frame;
}

} // namespace lf::node
