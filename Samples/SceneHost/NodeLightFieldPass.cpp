// The light field pass of the sample host, through the render-graph node's public C++ API (Plugin/Node):
// the node adopts the host's device, one asset per distinct asset file, one instance per LF_light_field
// placement, and execute() records into the host's frame after the opaque pass.
#include "Core/Error.hpp"
#include "Gpu/Context.hpp"
#include "LightFieldPass.hpp"
#include "Node/AssetSource.hpp"
#include "Node/LightFieldNode.hpp"
#include "Node/PassTimestamps.hpp"
#include "PlacedAssets.hpp"
#include "Scene/SceneAnimation.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>
#include <set>

namespace lf::host {
namespace {

node::ProxyKind proxyOf(scene::ProxyKind kind) {
    return kind == scene::ProxyKind::Box ? node::ProxyKind::Box : node::ProxyKind::Window;
}

node::FocusMode focusOf(scene::FocusMode mode) {
    switch (mode) {
    case scene::FocusMode::Precomputed:
        return node::FocusMode::Precomputed;
    case scene::FocusMode::Hybrid:
        return node::FocusMode::Hybrid;
    default:
        return node::FocusMode::Live;
    }
}

float numberOption(const std::string& field, const std::string& text, float min, float max) {
    try {
        std::size_t used = 0;
        const float value = std::stof(text, &used);
        if (used == text.size() && value >= min && value <= max)
            return value;
    } catch (const std::exception&) {
    }
    fail(Errc::BadAsset, field, ": '", text, "' is not a number in ", min, "..", max);
}

bool booleanOption(const std::string& field, const std::string& text) {
    if (text == "true" || text == "1")
        return true;
    if (text == "false" || text == "0")
        return false;
    fail(Errc::BadAsset, field, ": '", text, "' is not a boolean (true, false, 1 or 0)");
}

node::DepthMode depthModeOption(const std::string& field, const std::string& text) {
    if (text == "exact")
        return node::DepthMode::Exact;
    if (text == "proxy")
        return node::DepthMode::Proxy;
    if (text == "none")
        return node::DepthMode::None;
    fail(Errc::BadAsset, field, ": '", text, "' is not a depth mode (exact, proxy, none)");
}

// The composite's rays per pixel (NodeSettings::footprintSamples): 1, 4 or 16.
int footprintSamplesOption(const std::string& field, const std::string& value) {
    const float samples = numberOption(field, value, 1.0f, 16.0f);
    if (samples != std::floor(samples) || !node::validFootprintSamples(int(samples)))
        fail(Errc::BadAsset, field, ": expected 1, 4 or 16 (rays per pixel), got ", samples);
    return int(samples);
}

class NodeLightFieldPass final : public LightFieldPass {
public:
    NodeLightFieldPass(gpu::Context& context, const scene::Scene& scene, const PassOptions& options)
        : node_(gpu::hostVulkanOf(context)) {
        node::NodeSettings settings = node_.settings();
        std::map<std::filesystem::path, std::shared_ptr<node::NodeAsset>> assets;
        const std::vector<glm::mat4> rest = scene::worldTransformsAt(scene, -1, 0.0f);
        if (!options.fixedFocus.empty() && options.fixedFocus.size() != scene.lightFields.size())
            fail(Errc::InvalidArgument, "light field pass: ", options.fixedFocus.size(),
                 " fixed focus values for ", scene.lightFields.size(), " placements");
        const bool fixed = !options.fixedFocus.empty();
        for (std::size_t index = 0; index < scene.lightFields.size(); ++index) {
            const scene::LightFieldPlacement& placement = scene.lightFields[index];
            const std::string field = scene.source.string() + ": " + placementField(placement);
            node::InstanceDesc desc;
            bool levelOfDetail = node::AssetOptions{}.levelOfDetail;
            desc.proxy = proxyOf(placement.proxy);
            desc.focus = fixed ? node::FocusMode::Live : focusOf(options.focus.value_or(placement.focus));
            for (const auto& [key, value] : placement.options) {
                const std::string optionField = field + ".options." + key;
                if (key == "map_scale")
                    desc.mapScale = numberOption(optionField, value, 1.0f, 8.0f);
                else if (key == "edge_fade")
                    desc.edges.fadeCells = numberOption(optionField, value, 0.0f, 64.0f);
                else if (key == "margin")
                    desc.edges.marginCells = numberOption(optionField, value, 0.0f, 64.0f);
                else if (key == "view_fade")
                    desc.edges.viewFadePixels = numberOption(optionField, value, 0.0f, 256.0f);
                else if (key == "hypotheses")
                    settings.focus.hypotheses = int(numberOption(optionField, value, 2.0f, 256.0f));
                else if (key == "temporal_prior")
                    desc.temporalPrior = booleanOption(optionField, value);
                else if (key == "temporal_follow_steps")
                    settings.temporal.followSteps = int(numberOption(optionField, value, 0.0f, 16.0f));
                else if (key == "temporal_refresh_period")
                    settings.temporal.refreshPeriod = int(numberOption(optionField, value, 0.0f, 64.0f));
                else if (key == "temporal_scan_period")
                    settings.temporal.scanPeriod = int(numberOption(optionField, value, 1.0f, 64.0f));
                else if (key == "colour_history")
                    desc.colourHistory = booleanOption(optionField, value);
                else if (key == "history_weight")
                    settings.temporal.historyCurrentWeight = numberOption(optionField, value, 0.01f, 1.0f);
                else if (key == "level_of_detail")
                    levelOfDetail = booleanOption(optionField, value);
                else if (key == "footprint_samples")
                    settings.footprintSamples = footprintSamplesOption(optionField, value);
                else if (key == "view_disparity_tolerance")
                    settings.viewDisparityTolerance = numberOption(optionField, value, 0.0f, 8.0f);
                else if (key == "depth_mode")
                    desc.depth = depthModeOption(optionField, value);
                else
                    fail(Errc::BadAsset, optionField,
                         ": unknown option (options: map_scale, edge_fade, margin, view_fade, "
                         "hypotheses, depth_mode, temporal_prior, temporal_follow_steps, "
                         "temporal_refresh_period, temporal_scan_period, colour_history, history_weight, "
                         "level_of_detail, footprint_samples, view_disparity_tolerance)");
            }
            desc.temporalPrior = options.temporalPrior.value_or(desc.temporalPrior);
            desc.colourHistory = options.colourHistory.value_or(desc.colourHistory);
            levelOfDetail = options.levelOfDetail.value_or(levelOfDetail);
            auto& asset = assets[placement.asset];
            if (!asset || fixed) {
                node::AssetOptions assetOptions;
                assetOptions.computeCellMaps = desc.focus != node::FocusMode::Live;
                assetOptions.levelOfDetail = levelOfDetail;
                if (fixed) // one disparity: the fixed-focus blend
                    assetOptions.range =
                        FocusRange{options.fixedFocus[index], options.fixedFocus[index] + 1e-3f};
                asset = withPlacementContext(scene, placement, [&] {
                    return node_.createAsset(openPlacedAsset(scene, placement), assetOptions);
                });
            }
            const GridMetadata& grid = asset->grid();
            // The window is `size` wide: the asset is scaled uniformly so its grid extent fills it.
            const float extent = float(grid.spacingX * (grid.columns - 1));
            const float scale = placement.size.x / extent;
            desc.asset = asset;
            desc.model = rest[std::size_t(placement.node)] * glm::scale(glm::mat4(1.0f), glm::vec3(scale));
            desc.boxDepth = placement.proxy == scene::ProxyKind::Box ? placement.depth / scale : 0.0f;
            instances_.push_back({node_.createInstance(desc), placement.node, scale, index});
        }
        if (options.historyCurrentWeight)
            settings.temporal.historyCurrentWeight = *options.historyCurrentWeight;
        if (options.historyClampMargin)
            settings.temporal.historyClampMargin = *options.historyClampMargin;
        settings.temporal.steps = options.priorSteps.value_or(settings.temporal.steps);
        settings.temporal.scanPeriod = options.priorScanPeriod.value_or(settings.temporal.scanPeriod);
        settings.levelSpacing = options.levelSpacing.value_or(settings.levelSpacing);
        settings.levelBias = options.levelBias.value_or(settings.levelBias);
        settings.footprintSamples = options.footprintSamples.value_or(settings.footprintSamples);
        settings.viewDisparityTolerance =
            options.viewDisparityTolerance.value_or(settings.viewDisparityTolerance);
        settings.passTimestamps = options.passTimestamps || node::passTimesRequestedByEnvironment();
        node_.setSettings(settings);
        node_.compile({scene::kColourFormat, scene::kDepthFormat, node::DepthConvention::Standard});
        description_ = std::to_string(instances_.size()) + " drawn by the render-graph node (" +
                       std::to_string(assets.size()) + " assets)";
    }

    void recordViews(VkCommandBuffer cmd, VkImageView colour, VkImageView depth, VkExtent2D extent,
                     std::span<const PassCamera> cameras, const std::vector<glm::mat4>& world,
                     const FrameInfo& frame) override {
        for (const Instance& instance : instances_) {
            node::InstanceDesc desc = node_.instanceDesc(instance.id);
            const glm::mat4 model =
                world[std::size_t(instance.node)] * glm::scale(glm::mat4(1.0f), glm::vec3(instance.scale));
            if (desc.model != model) { // animated placements follow their node
                desc.model = model;
                node_.updateInstance(instance.id, desc);
            }
        }
        std::vector<node::ViewTarget> views;
        views.reserve(cameras.size());
        for (const PassCamera& camera : cameras) {
            node::ViewTarget view;
            view.camera.view = camera.view;
            view.camera.projection = camera.projection;
            view.colour = colour;
            view.depth = depth;
            view.extent = extent;
            view.viewport = camera.viewport;
            views.push_back(view);
        }
        node_.execute({cmd, frame.frame, frame.completedFrame, views});
    }

    std::size_t instanceCount() const override { return instances_.size(); }

    std::vector<DrawnPlacement> placements(const std::vector<glm::mat4>& world) const override {
        std::vector<DrawnPlacement> drawn;
        for (const Instance& instance : instances_) {
            const node::InstanceDesc& desc = node_.instanceDesc(instance.id);
            DrawnPlacement placement;
            placement.placement = instance.placement;
            placement.assetToWorld =
                world[std::size_t(instance.node)] * glm::scale(glm::mat4(1.0f), glm::vec3(instance.scale));
            placement.grid = desc.asset->grid();
            placement.box = desc.proxy == node::ProxyKind::Box;
            const FocusRange& range = desc.asset->range();
            placement.range = range;
            const float boxDepth =
                desc.boxDepth > 0.0f ? desc.boxDepth : float(placement.grid.depthFromDisparity(range.min));
            const node::ProxyShape shape =
                node::proxyShape(placement.grid, placement.box, desc.edges.marginCells, boxDepth);
            placement.proxyMin = glm::vec3(-shape.halfWidth, -shape.halfHeight, -shape.depth);
            placement.proxyMax = glm::vec3(shape.halfWidth, shape.halfHeight, 0.0f);
            drawn.push_back(placement);
        }
        return drawn;
    }
    std::string description() const override { return description_; }
    std::optional<node::PassTimes> passTimes(std::uint64_t frame) const override {
        return node_.passTimes(frame);
    }

    PassMemory memory() const override {
        PassMemory memory;
        std::set<const node::NodeAsset*> assets; // an asset placed twice is held once
        for (const Instance& instance : instances_) {
            memory.focusMaps += node_.instanceMemory(instance.id).total();
            const node::NodeAsset* asset = node_.instanceDesc(instance.id).asset.get();
            if (assets.insert(asset).second)
                memory.assets += asset->memory().total();
        }
        return memory;
    }

private:
    struct Instance {
        node::InstanceId id;
        int node;
        float scale;
        std::size_t placement; // index into Scene::lightFields
    };
    node::LightFieldNode node_;
    std::vector<Instance> instances_;
    std::string description_;
};

} // namespace

void LightFieldPass::record(VkCommandBuffer cmd, scene::RenderTarget& target, const scene::Camera& camera,
                            const std::vector<glm::mat4>& world, const FrameInfo& frame) {
    const PassCamera view{
        camera.view(), camera.projection(float(target.width()) / float(target.height())), {}};
    recordViews(cmd, target.colour().view(), target.depth().view(), {target.width(), target.height()},
                std::span(&view, 1), world, frame);
}

std::unique_ptr<LightFieldPass> createLightFieldPass(gpu::Context& context, const scene::Scene& scene,
                                                     const PassOptions& options) {
    return std::make_unique<NodeLightFieldPass>(context, scene, options);
}

} // namespace lf::host
