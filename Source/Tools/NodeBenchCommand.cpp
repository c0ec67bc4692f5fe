// lightfield bench node: the render-graph node's cost and memory per focus mode, in one run at one output
// size (docs/cli.md, docs/benchmarks.md "Node"): live, precomputed and hybrid GPU time of the node's
// commands (median of --repeat frames, timestamp queries in the hostless runner), texture fetches per pixel
// from the passes' loop counts, per-asset device memory and per-instance extra memory with several
// instances sharing one asset.
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Node/LightFieldNode.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Runner/HostlessRunner.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/NodeOptions.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <vector>

namespace lf::tools {

namespace {

constexpr int kSharingInstances = 4;

struct NodeBenchArguments {
    NodeSessionArguments session;
    int repeat = 5;
    std::optional<std::string> json;
};

Command declare(NodeBenchArguments& a) {
    Command command(
        "lightfield bench node", "render node: live/precomputed/hybrid GPU time, fetches per pixel, memory",
        "Times the node's live, precomputed and hybrid focus modes on one window proxy seen by the\n"
        "capture camera at the central cell's centre, at one output size, in one run; reports texture\n"
        "fetches per pixel and device memory per asset and per instance. Without DATASET: a synthetic\n"
        "layered 5 x 5 grid of 256 x 256 views (0.1 m spacing, 0.8 rad field of view, d0 = 3).");
    addNodeAssetOptions(command, a.session);
    command.section("benchmark")
        .integer("repeat", "N", a.repeat, {1, 100}, "frames per mode for the median time")
        .outputFile("json", a.json, "also write the results as JSON");
    addNodeFocusAndDevice(command, a.session);
    return command;
}

struct ModeResult {
    const char* name;
    node::FocusMode mode;
    double medianMs = 0.0;
    node::FetchCounts fetches;
};

int run(const NodeBenchArguments& a) {
    const int repeat = a.repeat;
    const NodeSession session = openNodeSession(a.session, node::DepthConvention::Standard, true);
    const FocusSettings& focus = session.focus;
    const GridMetadata& grid = session.grid;
    const int width = session.width, height = session.height;
    node::HostlessRunner& runner = *session.runner;
    node::LightFieldNode& lightFieldNode = *session.node;
    const std::shared_ptr<node::NodeAsset>& asset = session.asset;
    const node::Camera camera = outputCaptureCamera(session, 0.05f, 100.0f, node::DepthConvention::Standard);
    const node::RunnerView view{camera, {}};
    const float mapScale = float(focus.mapDivisor);

    std::printf("device: %s\noutput: %d x %d, asset: %d x %d views of %d x %d, %d hypotheses, map scale %g\n"
                "live scan: %s, %s, %s, %s edges\n",
                runner.context().deviceName().c_str(), width, height, grid.columns, grid.rows, grid.width,
                grid.height, focus.hypotheses, double(mapScale), std::string(optionName(focus.scan)).c_str(),
                std::string(optionName(focus.dispersion)).c_str(),
                std::string(optionName(focus.colourDistance)).c_str(),
                std::string(optionName(focus.edges)).c_str());
    std::vector<ModeResult> results{{"live", node::FocusMode::Live, 0.0, {}},
                                    {"precomputed", node::FocusMode::Precomputed, 0.0, {}},
                                    {"hybrid", node::FocusMode::Hybrid, 0.0, {}}};
    // The modes take turns within each repeat, so a change in the machine's speed during the run (lavapipe
    // shares the CPU) moves them together and leaves their ratios alone.
    std::vector<std::vector<double>> times(results.size());
    for (int i = 0; i < repeat; ++i) {
        for (std::size_t m = 0; m < results.size(); ++m) {
            node::InstanceDesc desc;
            desc.asset = asset;
            desc.focus = results[m].mode;
            desc.mapScale = mapScale;
            const node::InstanceId id = lightFieldNode.createInstance(desc);
            runner.render(lightFieldNode, std::span(&view, 1)); // warm-up: pipelines, first-use allocations
            times[m].push_back(runner.render(lightFieldNode, std::span(&view, 1)).nodeMs);
            lightFieldNode.destroyInstance(id, runner.frame());
        }
    }
    for (std::size_t m = 0; m < results.size(); ++m) {
        results[m].medianMs = median(times[m]);
        results[m].fetches = node::fetchesPerPixel(results[m].mode, lightFieldNode.settings(), mapScale);
    }

    // Memory: one asset, several instances sharing it.
    std::vector<node::InstanceId> shared;
    for (int i = 0; i < kSharingInstances; ++i) {
        node::InstanceDesc desc;
        desc.asset = asset;
        desc.mapScale = mapScale;
        desc.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.05f * float(i), 0.0f, 0.0f));
        shared.push_back(lightFieldNode.createInstance(desc));
    }
    runner.render(lightFieldNode, std::span(&view, 1));
    const node::AssetMemory assetMemory = asset->memory();
    const std::uint64_t perInstance = lightFieldNode.instanceMemory(shared.front()).total();

    std::printf("\n%-12s %10s %10s %12s %10s %10s %10s\n", "mode", "GPU ms", "vs live", "fetches/px", "focus",
                "filter", "composite");
    for (const ModeResult& r : results)
        std::printf("%-12s %10.3f %9.2fx %12.1f %10.1f %10.1f %10.1f\n", r.name, r.medianMs,
                    r.medianMs > 0 ? results[0].medianMs / r.medianMs : 0.0, r.fetches.total(),
                    r.fetches.focus, r.fetches.filter, r.fetches.composite);
    std::printf("\nasset memory: views %.2f MiB (%d of %d resident), their pyramid level %.2f MiB, level of "
                "detail %.2f MiB, cell maps %.2f MiB, view disparity %.2f MiB, total %.2f MiB\n",
                double(assetMemory.views) / 1048576.0, assetMemory.viewsResident, assetMemory.viewCount,
                double(assetMemory.coarseViews) / 1048576.0, double(assetMemory.viewLevels) / 1048576.0,
                double(assetMemory.cellMaps) / 1048576.0, double(assetMemory.viewDisparity) / 1048576.0,
                double(assetMemory.total()) / 1048576.0);
    std::printf("instances: %d sharing the asset's data, %.2f MiB extra each (focus maps); %d instances: "
                "%.2f MiB in all\n",
                kSharingInstances, double(perInstance) / 1048576.0, kSharingInstances,
                double(assetMemory.total() + kSharingInstances * perInstance) / 1048576.0);

    if (a.json) {
        nlohmann::json json;
        json["device"] = runner.context().deviceName();
        json["output"] = {width, height};
        json["grid"] = {grid.columns, grid.rows, grid.width, grid.height};
        json["hypotheses"] = focus.hypotheses;
        json["scan"] = optionName(focus.scan);
        json["dispersion"] = optionName(focus.dispersion);
        json["colour_distance"] = optionName(focus.colourDistance);
        json["edges"] = optionName(focus.edges);
        json["map_scale"] = mapScale;
        json["repeat"] = repeat;
        for (const ModeResult& r : results)
            json["modes"][r.name] = {
                {"gpu_ms", r.medianMs},
                {"speedup_vs_live", r.medianMs > 0 ? results[0].medianMs / r.medianMs : 0.0},
                {"fetches_per_pixel", r.fetches.total()},
                {"focus_fetches", r.fetches.focus},
                {"filter_fetches", r.fetches.filter},
                {"composite_fetches", r.fetches.composite}};
        json["asset_memory"] = {{"views_bytes", assetMemory.views},
                                {"coarse_views_bytes", assetMemory.coarseViews},
                                {"view_levels_bytes", assetMemory.viewLevels},
                                {"cell_map_bytes", assetMemory.cellMaps},
                                {"view_disparity_bytes", assetMemory.viewDisparity},
                                {"total_bytes", assetMemory.total()},
                                {"views_resident", assetMemory.viewsResident},
                                {"view_count", assetMemory.viewCount}};
        json["instance_memory_bytes"] = perInstance;
        json["sharing_instances"] = kSharingInstances;
        writeTextFileAtomically(*a.json, json.dump(2) + "\n");
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> benchNodeCommand() {
    return std::make_unique<cli::DeclaredCommand<NodeBenchArguments>>(declare, run);
}

} // namespace lf::tools
