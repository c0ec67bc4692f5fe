#include "Node/LightFieldNode.hpp"

#include "Core/Error.hpp"
#include "Node/CompositePass/CompositePass.hpp"
#include "Node/DrawPlan.hpp"
#include "Node/FilterPass/FilterPass.hpp"
#include "Node/FocusPass/FocusPass.hpp"
#include "Node/FrameArena.hpp"
#include "Render/BlockPattern.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lf::node {

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

} // namespace

NodeRequirements LightFieldNode::requirements() {
    NodeRequirements requirements;
    requirements.apiVersion = gpu::deviceRequirements().apiVersion;
    return requirements;
}

LightFieldNode::LightFieldNode(const gpu::HostVulkan& host, gpu::LogCallback log, NodeSettings settings)
    : context_(std::make_unique<gpu::Context>(host, std::move(log))),
      arenas_(std::make_unique<FrameArenas>()) {
    setSettings(settings);
}

LightFieldNode::~LightFieldNode() {
    instances_.clear();
    arenas_->clear();
    retired_.clear();
}

void LightFieldNode::setSettings(const NodeSettings& settings) {
    validate(settings.focus);
    if (settings.hybridSteps < 1 || settings.hybridSteps > 16)
        fail(Errc::InvalidArgument, "node settings: hybridSteps must be 1..16, got ", settings.hybridSteps);
    if (!validFootprintSamples(settings.footprintSamples))
        fail(Errc::InvalidArgument, "node settings: footprintSamples must be 1, 4 or 16, got ",
             settings.footprintSamples);
    if (settings.fixedPointIterations < 1 || settings.fixedPointIterations > 16)
        fail(Errc::InvalidArgument, "node settings: fixedPointIterations must be 1..16, got ",
             settings.fixedPointIterations);
    const TemporalSettings& t = settings.temporal;
    if (t.steps < 1 || t.steps > 16)
        fail(Errc::InvalidArgument, "node settings: temporal.steps must be 1..16, got ", t.steps);
    if (t.iterations < 1 || t.iterations > 16)
        fail(Errc::InvalidArgument, "node settings: temporal.iterations must be 1..16, got ", t.iterations);
    if (t.followSteps < 0 || t.followSteps > 16)
        fail(Errc::InvalidArgument, "node settings: temporal.followSteps must be 0..16, got ", t.followSteps);
    if (!(settings.viewDisparityTolerance >= 0.0f && settings.viewDisparityTolerance <= 8.0f))
        fail(Errc::InvalidArgument,
             "node settings: viewDisparityTolerance must be in [0, 8] hypothesis steps, got ",
             settings.viewDisparityTolerance);
    if (!(settings.levelBias >= -2.0f && settings.levelBias <= 4.0f))
        fail(Errc::InvalidArgument, "node settings: levelBias must be in [-2, 4] levels, got ",
             settings.levelBias);
    if (t.refreshPeriod < 0 || t.refreshPeriod > 64)
        fail(Errc::InvalidArgument, "node settings: temporal.refreshPeriod must be 0..64, got ",
             t.refreshPeriod);
    if (t.scanPeriod < 1 || t.scanPeriod > 64)
        fail(Errc::InvalidArgument, "node settings: temporal.scanPeriod must be 1..64, got ", t.scanPeriod);
    if (!(t.cutDistance > 0.0f && t.cutDistance <= 10.0f))
        fail(Errc::InvalidArgument, "node settings: temporal.cutDistance must be in (0, 10], got ",
             t.cutDistance);
    if (!(t.cutAngle > 0.0f && t.cutAngle <= 3.1416f))
        fail(Errc::InvalidArgument, "node settings: temporal.cutAngle must be in (0, pi] radians, got ",
             t.cutAngle);
    if (!(t.historyCurrentWeight > 0.0f && t.historyCurrentWeight <= 1.0f))
        fail(Errc::InvalidArgument, "node settings: temporal.historyCurrentWeight must be in (0, 1], got ",
             t.historyCurrentWeight);
    if (!(t.historyDepthTolerance > 0.0f && t.historyDepthTolerance <= 1.0f))
        fail(Errc::InvalidArgument, "node settings: temporal.historyDepthTolerance must be in (0, 1], got ",
             t.historyDepthTolerance);
    if (!(t.historyClampMargin >= 0.0f && t.historyClampMargin <= 1.0f))
        fail(Errc::InvalidArgument, "node settings: temporal.historyClampMargin must be in [0, 1], got ",
             t.historyClampMargin);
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
    // Before the settings change, so a failure leaves the node as it was; only a focus change recompiles (a
    // host that turns the temporal prior's knobs keeps its pipelines: seconds each on lavapipe).
    if (focus_ && !(f == settings_.focus))
        adoptFocusPass(std::make_unique<FocusPass>(*context_, f));
    settings_ = settings;
}

void LightFieldNode::adoptFocusPass(std::unique_ptr<FocusPass> pass) {
    // Frames in flight may still run the old pipelines, and frame arenas hold sets of their layouts.
    if (focus_)
        retired_.retire(lastFrame_, std::move(focus_));
    arenas_->dropAll([&](std::uint64_t frame, std::unique_ptr<FrameArena> arena) {
        retired_.retire(frame, std::move(arena));
    });
    focus_ = std::move(pass);
}

std::vector<ResourceDecl> LightFieldNode::reflect() const {
    ResourceDecl colour;
    colour.name = "colour";
    colour.kind = ResourceKind::ColourTarget;
    colour.access = ResourceAccess::ReadWrite; // blended at the proxy's faded edges
    colour.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    colour.accessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    colour.maxCount = kMaxCameras;
    ResourceDecl depth;
    depth.name = "depth";
    depth.kind = ResourceKind::DepthTarget;
    depth.access = ResourceAccess::ReadWrite; // tested against the host's geometry, written from the focus
    depth.layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.stages = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    depth.accessMask =
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    depth.maxCount = kMaxCameras;
    ResourceDecl camera;
    camera.name = "camera";
    camera.kind = ResourceKind::CameraData; // view and projection matrices, passed by value in ViewTarget
    camera.access = ResourceAccess::Read;
    camera.maxCount = kMaxCameras;
    if (compiled()) {
        colour.format = composite_->compiled().colourFormat;
        depth.format = composite_->compiled().depthFormat;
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
    if (!focus_)
        adoptFocusPass(std::make_unique<FocusPass>(*context_, settings_.focus));
    if (!filter_)
        filter_ = std::make_unique<FilterPass>(*context_);
    auto composite = std::make_unique<CompositePass>(*context_, desc);
    // A recompile may happen while frames that use the old pipeline are in flight; frame arenas hold
    // descriptor pools of the old layouts: they are not recycled across a compile.
    if (composite_)
        retired_.retire(lastFrame_, std::move(composite_));
    arenas_->dropAll([&](std::uint64_t frame, std::unique_ptr<FrameArena> arena) {
        retired_.retire(frame, std::move(arena));
    });
    composite_ = std::move(composite);
}

std::shared_ptr<NodeAsset> LightFieldNode::createAsset(std::shared_ptr<AssetSource> source,
                                                       const AssetOptions& options) {
    // A node with the per-view focus off never reads the views' own disparity: not decoded, not uploaded.
    AssetOptions used = options;
    used.viewDisparity = options.viewDisparity && settings_.viewDisparityTolerance > 0.0f;
    return std::make_shared<NodeAsset>(*context_, std::move(source), used);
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
    if (desc.colourHistory && !context_->features().fragmentStoresAndAtomics)
        fail(
            Errc::Unsupported,
            "instance: the colour history is written by the composite's fragment shader and needs the device "
            "feature fragmentStoresAndAtomics, which the host did not enable (gpu::deviceRequirements)");
    if (desc.depth != DepthMode::Exact && desc.depth != DepthMode::Proxy && desc.depth != DepthMode::None)
        fail(Errc::InvalidArgument, "instance: depth mode ", int(desc.depth),
             " is not exact (0), proxy (1) or none (2)");
}

InstanceId LightFieldNode::createInstance(const InstanceDesc& desc) {
    validateInstance(desc);
    const InstanceId id = nextInstance_++;
    instances_.emplace(id, std::make_unique<InstanceState>(InstanceState{desc, {}}));
    return id;
}

InstanceState& LightFieldNode::instance(InstanceId id) {
    const auto found = instances_.find(id);
    if (found == instances_.end())
        fail(Errc::InvalidArgument, "no instance ", id, " in this node");
    return *found->second;
}

const InstanceState& LightFieldNode::instance(InstanceId id) const {
    const auto found = instances_.find(id);
    if (found == instances_.end())
        fail(Errc::InvalidArgument, "no instance ", id, " in this node");
    return *found->second;
}

std::optional<PassTimes> LightFieldNode::passTimes(std::uint64_t frame) const {
    return arenas_->times(frame);
}

const InstanceDesc& LightFieldNode::instanceDesc(InstanceId id) const {
    return instance(id).desc;
}

void LightFieldNode::updateInstance(InstanceId id, const InstanceDesc& desc) {
    InstanceState& target = instance(id);
    validateInstance(desc);
    if (desc.asset != target.desc.asset) // the previous focus and colours were another light field's
        for (CameraState& state : target.cameras) {
            state.temporal.drop();
            state.colourHistory.drop();
        }
    target.desc = desc;
}

void LightFieldNode::destroyInstance(InstanceId id, std::uint64_t frame) {
    instance(id); // throws for an unknown id
    retired_.retire(frame, std::move(instances_.at(id)));
    instances_.erase(id);
}

InstanceMemory LightFieldNode::instanceMemory(InstanceId id) const {
    InstanceMemory memory;
    memory.focusMaps = instance(id).focusMapBytes();
    memory.colourHistory = instance(id).colourHistoryBytes();
    return memory;
}

ArenaSize LightFieldNode::arenaSize(std::size_t cameras) const {
    ArenaSize size;
    size.items = std::max<std::size_t>(1, instances_.size() * cameras);
    for (const auto& [id, inst] : instances_)
        size.maxViews = std::max(size.maxViews, inst->desc.asset->grid().viewCount());
    size.setsPerItem = FocusPass::kSetsPerItem + FilterPass::setsPerItem(settings_.focus.filters) +
                       CompositePass::kSetsPerItem;
    size.timestamps = settings_.passTimestamps;
    return size;
}

std::vector<std::vector<DrawItem>> LightFieldNode::plan(const ExecuteContext& ctx, FrameArena& arena) {
    // Geometry and views of every item; the views are read and staged now, before any command.
    std::vector<std::vector<DrawItem>> items(ctx.views.size());
    for (std::size_t v = 0; v < ctx.views.size(); ++v) {
        for (auto& [id, inst] : instances_) {
            const GridMetadata& grid = inst->desc.asset->grid();
            std::optional<DrawItem> item =
                planDraw(*inst, v, ctx.views[v], blockRadiusFor(settings_.focus, grid.width, grid.height));
            if (!item)
                continue;
            NodeAsset& asset = *inst->desc.asset;
            asset.beginFrame(ctx.frame, ctx.completedFrame);
            const std::uint64_t uploadsBefore = asset.residency().uploads;
            asset.stage(item->views);
            frameViews_.needed += int(item->views.size());
            frameViews_.uploaded += int(asset.residency().uploads - uploadsBefore);
            items[v].push_back(std::move(*item));
        }
    }
    // Then the resources and sets of each item, over the views' final slots.
    for (std::vector<DrawItem>& cameraItems : items)
        for (DrawItem& item : cameraItems)
            resolve(item, arena, ctx.frame, ctx.cameraCut);
    for (std::size_t v = 0; v < ctx.views.size(); ++v)
        if (!items[v].empty())
            arena.framebuffers.push_back(composite_->framebuffer(ctx.views[v]));
    return items;
}

shader::HistoryParams LightFieldNode::resolveColourHistory(DrawItem& item, std::uint64_t frame,
                                                           bool cameraCut) {
    InstanceState& inst = *item.instance;
    if (!inst.desc.colourHistory)
        return {};
    CameraState& state = inst.camera(item.camera);
    ColourHistory& history = state.colourHistory;
    ColourHistory replaced;
    history.ensure(*context_, int(item.rays.viewportSize.x), int(item.rays.viewportSize.y), replaced);
    if (replaced.made())
        retired_.retire(frame, std::make_unique<ColourHistory>(std::move(replaced)));
    // The prior's cuts; planned before this item's previousModelView is replaced by this frame's.
    if (cameraCut || !state.previousModelView ||
        isCameraCut(settings_.temporal, *state.previousModelView, item.modelView, inst.desc.asset->grid()))
        history.drop();
    return history.params(settings_.temporal, item.rays, history.usable(lastFrame_));
}

shader::PriorRays LightFieldNode::resolvePrior(DrawItem& item, bool cameraCut) {
    InstanceState& inst = *item.instance;
    CameraState& state = inst.camera(item.camera);
    TemporalHistory& history = state.temporal;
    const bool wanted = inst.desc.temporalPrior && focus_->scansAroundPrior(inst.desc.focus);
    if (!wanted || cameraCut || !state.previousModelView ||
        isCameraCut(settings_.temporal, *state.previousModelView, item.modelView, inst.desc.asset->grid()))
        history.drop();
    item.focus.prior = history.valid;
    if (!history.valid) {
        item.focus.previousMap = nullptr;
        item.focus.previousAges = nullptr;
        item.focus.previousRaw = nullptr;
        return {};
    }
    // A still camera (live): the prior is the previous scan's map before the filter chain, and the tiles take
    // turns for the full scan (docs/node.md "Temporal prior").
    const bool live = focus_->scansLive(inst.desc.focus);
    const bool still = live && history.rawWritten && sameRays(history.rays, item.rays);
    item.focus.previousMap = still ? &history.previous.raw : &history.previous.maps[history.resultIndex];
    item.focus.previousAges = history.rawWritten ? &history.previous.age : nullptr;
    item.focus.previousRaw = history.rawWritten ? &history.previous.raw : nullptr;
    const FocusRange& range = inst.desc.asset->range();
    return priorRays(history, settings_.temporal,
                     (range.max - range.min) / float(std::max(settings_.focus.hypotheses - 1, 1)), still,
                     live);
}

void LightFieldNode::resolve(DrawItem& item, FrameArena& arena, std::uint64_t frame, bool cameraCut) {
    InstanceState& inst = *item.instance;
    const InstanceDesc& desc = inst.desc;
    const NodeAsset& asset = *desc.asset;
    const GridMetadata& grid = asset.grid();
    item.rays.levelBias = asset.viewLevelCount() > 1 ? settings_.levelBias : 0.0f;
    const ScreenRect viewport{int(item.rays.viewportOrigin.x), int(item.rays.viewportOrigin.y),
                              int(item.rays.viewportSize.x), int(item.rays.viewportSize.y)};
    // Maps at the viewport's size / mapScale, so they are not remade as the proxy's rectangle changes.
    FocusMaps& maps = inst.camera(item.camera).focusMaps;
    std::vector<FocusMaps> replaced;
    focus_->ensureMaps(
        maps, std::max(item.focus.mapWidth, int(std::ceil(float(viewport.width) / desc.mapScale))),
        std::max(item.focus.mapHeight, int(std::ceil(float(viewport.height) / desc.mapScale))),
        desc.temporalPrior && focus_->scansLive(desc.focus), replaced); // the prior's fallback list
    for (FocusMaps& old : replaced)
        retired_.retire(frame, std::move(old));

    // The block's radius, from the views' px to the target's (the ratio of the two focal lengths).
    const float radius = blockRadiusFor(settings_.focus, grid.width, grid.height) * item.hostFocal /
                         float(grid.focalLengthX());
    FocusItem& f = item.focus;
    f.asset = &asset;
    f.maps = &maps;
    f.mode = desc.focus;
    f.params = focus_->params(settings_, desc.focus, radius, desc.mapScale, asset);
    f.levels = asset.viewLevelCount() > 1;
    CompositeItem& c = item.composite;
    c.params = composite_->params(settings_.focus, desc.depth);
    c.params.footprintSamples = settings_.footprintSamples;
    if (asset.hasViewDisparity() && settings_.viewDisparityTolerance > 0.0f) {
        // In hypothesis steps of the live scan (the focus map's resolution in disparity).
        const FocusRange& range = asset.range();
        c.params.viewDisparityTolerance = settings_.viewDisparityTolerance * (range.max - range.min) /
                                          float(std::max(settings_.focus.hypotheses - 1, 1));
        c.params.viewDisparityDivisor = asset.viewDisparityDivisor();
    }
    c.viewDisparity = c.params.viewDisparityTolerance > 0.0f;

    // The item's blocks and its snapshot of the asset's view -> slot table (the frame's views are all staged
    // by now).
    ItemBlocks blocks;
    blocks.rays = item.rays;
    blocks.prior = resolvePrior(item, cameraCut);
    blocks.focus = f.params;
    blocks.composite = c.params;
    blocks.history = resolveColourHistory(item, frame, cameraCut);
    const ItemBuffers buffers = arena.push(blocks, asset.slotTable());
    arena.assets.push_back(desc.asset);

    f.buffers = buffers;
    focus_->preparePipelines(f);
    focus_->writeSets(f, arena.sets);

    item.filtered = desc.focus == FocusMode::Hybrid || focus_->scansLive(desc.focus);
    c.asset = &asset;
    item.resultIndex = FilterPass::resultIndex(settings_.focus.filters, item.filtered);
    c.focusMap = &maps.maps[item.resultIndex];
    c.rect = item.rect;
    c.backdrop = desc.depth == DepthMode::None;
    c.buffers = buffers;
    c.levels = f.levels;
    c.history = desc.colourHistory ? &inst.camera(item.camera).colourHistory : nullptr;
    composite_->preparePipelines(c);
    composite_->writeSet(c, arena.sets);
}

void LightFieldNode::record(const ExecuteContext& ctx, FrameArena& arena,
                            std::vector<std::vector<DrawItem>>& items) {
    const VkCommandBuffer cmd = ctx.commandBuffer;
    PassTimestamps& stamps = arena.timestamps;
    stamps.stamp(cmd, PassKind::Start);
    // Every view the frame needs is uploaded first, once per asset.
    for (auto& [id, inst] : instances_)
        inst->desc.asset->recordStaged(cmd);
    stamps.stamp(cmd, PassKind::Upload);
    const auto stampFocus = [&](FocusDispatch dispatch) {
        stamps.stamp(cmd, dispatch == FocusDispatch::PyramidCoarse   ? PassKind::FocusCoarse
                          : dispatch == FocusDispatch::AroundPrior   ? PassKind::Prior
                          : dispatch == FocusDispatch::PriorFallback ? PassKind::PriorFallback
                                                                     : PassKind::Focus);
    };
    std::size_t framebuffer = 0;
    for (std::size_t v = 0; v < ctx.views.size(); ++v) {
        if (items[v].empty())
            continue;
        std::vector<CompositeItem> composites;
        for (DrawItem& item : items[v]) {
            focus_->record(cmd, item.focus,
                           stamps.enabled() ? stampFocus : std::function<void(FocusDispatch)>{});
            filter_->record(cmd, settings_.focus.filters, settings_.focus.guideSigma, item.filtered,
                            item.focus, arena.sets);
            CompositePass::prepare(cmd, item.composite);
            stamps.stamp(cmd, PassKind::Filter);
            composites.push_back(item.composite);
            ++arena.itemsRecorded;
        }
        composite_->record(cmd, arena.framebuffers[framebuffer++], viewportOf(ctx.views[v]), composites);
        stamps.stamp(cmd, PassKind::Composite);
    }
}

void LightFieldNode::execute(const ExecuteContext& ctx) {
    if (!compiled())
        fail(Errc::InvalidArgument,
             "execute: the node is not compiled (call compile with the targets' formats first)");
    if (ctx.commandBuffer == VK_NULL_HANDLE)
        fail(Errc::InvalidArgument, "execute: no command buffer");
    if (ctx.views.empty() || ctx.views.size() > kMaxCameras)
        fail(Errc::InvalidArgument, "execute: 1 to ", kMaxCameras, " cameras, got ", ctx.views.size());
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
    frameViews_ = {};
    std::unique_ptr<FrameArena> arena =
        arenas_->take(*context_, arenaSize(ctx.views.size()), ctx.completedFrame);
    std::vector<std::vector<DrawItem>> items;
    try {
        items = plan(ctx, *arena);
    } catch (...) {
        // Nothing was recorded: the views staged for this frame are forgotten, the arena is free again.
        for (auto& [id, inst] : instances_)
            inst->desc.asset->abandonStaged();
        arenas_->giveBack(std::move(arena));
        throw;
    }
    // The plan holds: remember the cameras and ask the sources for the next frame's views.
    for (std::vector<DrawItem>& cameraItems : items) {
        for (DrawItem& item : cameraItems) {
            item.instance->desc.asset->prefetch(item.nextViews);
            frameViews_.prefetched += int(item.nextViews.size());
            item.instance->camera(item.camera).previousModelView = item.modelView;
        }
    }
    record(ctx, *arena, items);
    // Recorded: the maps each prior-scanning item wrote are its next frame's history.
    for (std::vector<DrawItem>& cameraItems : items) {
        for (DrawItem& item : cameraItems) {
            InstanceState& inst = *item.instance;
            CameraState& state = inst.camera(item.camera);
            if (inst.desc.temporalPrior && focus_->scansAroundPrior(inst.desc.focus))
                commitHistory(state.focusMaps, state.temporal, item.rays, item.resultIndex,
                              item.focus.prior && focus_->scansLive(inst.desc.focus));
            if (inst.desc.colourHistory)
                state.colourHistory.advance(ctx.frame, item.rays);
        }
    }
    arenas_->submitted(ctx.frame, std::move(arena));
    lastFrame_ = ctx.frame;
}

} // namespace lf::node
