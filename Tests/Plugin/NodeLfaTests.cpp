// A cooked .lfa as a node asset: the per-cell focus maps `cook --focus-maps` stored drive the precomputed
// mode (none computed at run time), and the views stream through the .lfa view cache.
#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Cook/Cooker.hpp"
#include "Core/Metrics.hpp"
#include "Node/LfaAssetSource.hpp"
#include "NodeFixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

namespace lf::test {

TEST_CASE("Precomputed focus from a cooked .lfa's stored maps, views streamed from its cache",
          "[node][gpu][lfa]") {
    const std::filesystem::path root = std::filesystem::path(LF_TEST_TMP) / "node-lfa";
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    writeLightFieldFolder(root / "layered", lightField);
    cook::CookSettings settings;
    settings.maxLossDb.reset(); // a fixed quality: the test is about the node's .lfa source
    settings.focusMaps = true;
    cook::cookFolder(root / "layered", root / "layered.lfa", settings);

    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    // The reference: the same light field in memory with maps computed by the node's renderer.
    node::LightFieldSource memory(lightField);
    node::AssetOptions computed;
    computed.computeCellMaps = true;
    node::InstanceDesc desc;
    desc.asset = node->createAsset(memory, computed);
    desc.focus = node::FocusMode::Precomputed;
    const node::InstanceId reference = node->createInstance(desc);

    auto lfa = std::make_shared<node::LfaAssetSource>(root / "layered.lfa");
    CHECK(lfa->grid().fovX == Approx(grid.fovX));
    CHECK(lfa->grid().d0 == Approx(grid.d0));
    REQUIRE(lfa->cellFocusMaps().has_value());
    node::AssetOptions streamed;
    streamed.residentViews = 4; // views decoded on demand
    const auto asset = node->createAsset(lfa, streamed);
    CHECK(asset->hasCellMaps());

    const node::RunnerView view{
        node::captureCamera(grid, 1.5f, 0.5f, 0.05f, 50.0f, node::DepthConvention::Standard), {}};
    const node::RunnerFrame expected = runner.render(*node, std::span(&view, 1));
    node->destroyInstance(reference, runner.frame());
    desc.asset = asset;
    node->createInstance(desc);
    const node::RunnerFrame fromFile = runner.render(*node, std::span(&view, 1));
    const double p = interiorPsnr(fromFile.colour, expected.colour);
    INFO("the .lfa (decoded views, stored CPU-made maps) against memory (GPU-made maps): PSNR " << p
                                                                                                << " dB");
    CHECK(p >= 32.0); // the views are VP9-coded at the cooker's default quality
    // In precomputed mode the depth comes from the maps alone: the stored (CPU-made) maps agree with the
    // node's GPU-made ones as the renderer's GPU/CPU tolerance allows (a few % of texels a step apart).
    int agree = 0;
    for (std::size_t i = 0; i < fromFile.depth.data.size(); ++i)
        agree += std::abs(fromFile.depth.data[i] - expected.depth.data[i]) <= 0.01f * expected.depth.data[i]
                     ? 1
                     : 0;
    INFO("depth within 1 %: " << agree << " of " << fromFile.depth.data.size());
    CHECK(agree >= int(fromFile.depth.data.size() * 95 / 100));
    // Decoded on demand: the views its rays need, the cell's four and those its border rays slide into (a
    // capture camera's border rays meet points the cell's views did not see): all nine of this grid.
    CHECK(node->lastFrameViews().needed == 9);
    CHECK(node->lastFrameViews().uploaded == 9);
    CHECK(lfa->cacheStats().decodes >= 9);
    requireCleanValidation(runner, *node);
}

TEST_CASE("A cooked .lfa's source hands out each view's disparity, decoded once at the first ask",
          "[node][lfa][gpu][view-disparity]") {
    const std::filesystem::path root = std::filesystem::path(LF_TEST_TMP) / "node-lfa-depth";
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
    const GridMetadata grid = nodeGrid(32); // range [-1.1, 2.0], d0 = 3
    const SyntheticScene scene = layeredScene(32, 32);
    writeLightFieldFolder(root / "layered", makeSyntheticLightField(scene, grid));
    std::vector<ImageF> depths;
    for (int row = 0; row < grid.rows; ++row)
        for (int column = 0; column < grid.columns; ++column) {
            ImageF depth = syntheticDisparity(scene, grid, float(column), float(row));
            for (float& z : depth.data)
                z = float(grid.depthFromDisparity(double(z)));
            depths.push_back(depth);
        }
    writeFolderViewDepth(root / "layered", grid, depths);
    cook::CookSettings settings;
    settings.maxLossDb.reset();
    cook::cookFolder(root / "layered", root / "layered.lfa", settings);

    // The folder's maps (box's reader) against the .lfa source's: the lossless 8-bit codes' half step.
    const std::optional<ViewDisparityMaps> folder = readFolderViewDisparity(root / "layered", grid);
    REQUIRE(folder);
    node::LfaAssetSource lfa(root / "layered.lfa");
    CHECK(lfa.viewDisparityLoad().bytes == 0); // not decoded when the file opens
    const std::optional<ViewDisparityMaps> maps = lfa.viewDisparityMaps();
    REQUIRE(maps);
    CHECK(maps->divisor == 1);
    CHECK(maps->width == 32);
    REQUIRE(maps->maps.size() == folder->maps.size());
    const float halfCode = 0.5f * (2.0f + 1.1f) * (1.0f + 4.0f / 32.0f) / 255.0f + 1e-5f;
    float worst = 0.0f;
    for (std::size_t v = 0; v < maps->maps.size(); ++v)
        for (std::size_t i = 0; i < maps->maps[v].data.size(); ++i)
            worst = std::max(worst, std::abs(maps->maps[v].data[i] - folder->maps[v].data[i]));
    INFO("worst difference " << worst << " px, half a code " << halfCode);
    CHECK(worst <= halfCode);
    CHECK(lfa.viewDisparityLoad().bytes == 9u * 32u * 32u * 4u);

    // A node with the per-view focus off never asks: its asset holds the 2-byte placeholder and the file's
    // maps stay undecoded; a node with it on decodes them and holds them as R16F.
    node::HostlessRunner runner(runnerOptions(32));
    node::NodeSettings off;
    off.viewDisparityTolerance = 0.0f;
    node::LfaAssetSource unasked(root / "layered.lfa");
    auto offNode = makeNode(runner, off);
    auto onNode = makeNode(runner);
    const auto offAsset = offNode->createAsset(unasked);
    CHECK_FALSE(offAsset->hasViewDisparity());
    CHECK(offAsset->memory().viewDisparity == 2u);
    CHECK(unasked.viewDisparityLoad().bytes == 0);
    const auto onAsset = onNode->createAsset(unasked);
    CHECK(onAsset->hasViewDisparity());
    CHECK(onAsset->memory().viewDisparity == 9u * 32u * 32u * 2u);
    CHECK(unasked.viewDisparityLoad().bytes == 9u * 32u * 32u * 4u);

    // Overridden camera fields: the same depths in the source's units.
    LoadOptions overrides;
    overrides.d0 = 2.0;
    node::LfaAssetSource shifted(root / "layered.lfa", overrides);
    const ViewDisparityMaps moved = *shifted.viewDisparityMaps();
    CHECK(moved.maps[4].data[7] == Approx(maps->maps[4].data[7] + 1.0f));

    // Cooked without: none.
    settings.viewDisparity = false;
    cook::cookFolder(root / "layered", root / "bare.lfa", settings);
    CHECK_FALSE(node::LfaAssetSource(root / "bare.lfa").viewDisparityMaps());
}

} // namespace lf::test
