// Per-view disparity (docs/node.md "Per-view disparity", issue 11 must-show 3): an asset that carries what
// each view saw lets every composite ray choose, among the focus map's values around its pixel, the surface
// the views saw there, where the colours alone (the focus scan) may settle on another; a corner view that saw
// something in front of the point is left out of the blend. Assets without it draw as before.
#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Node/ViewDisparityTexture.hpp"
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace lf::test {
namespace {

using Catch::Matchers::Contains;

constexpr int kSize = 64;

// Each view's exact disparity (−d0 where no layer covers it, as a capture's "no geometry").
ViewDisparityMaps exactDisparity(const SyntheticScene& scene, const GridMetadata& grid) {
    ViewDisparityMaps maps;
    maps.width = grid.width;
    maps.height = grid.height;
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            ImageF map = syntheticDisparity(scene, grid, float(c), float(r));
            for (float& d : map.data)
                d = std::isnan(d) ? float(-grid.d0) : d;
            maps.maps.push_back(std::move(map));
        }
    return maps;
}

// Pixels of the novel view within 2 px of a change of the true disparity (the silhouettes), inside the
// frame's outer 2 px.
std::vector<std::uint8_t> silhouettes(const ImageF& disparity) {
    std::vector<std::uint8_t> mask(disparity.data.size(), 0);
    for (int y = 2; y < disparity.height - 2; ++y)
        for (int x = 2; x < disparity.width - 2; ++x) {
            float lo = 1e30f, hi = -1e30f;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    lo = std::min(lo, disparity.at(x + dx, y + dy));
                    hi = std::max(hi, disparity.at(x + dx, y + dy));
                }
            mask[std::size_t(y) * std::size_t(disparity.width) + std::size_t(x)] = hi - lo > 0.25f ? 1 : 0;
        }
    return mask;
}

struct Frame {
    ImageF colour;
    ImageF disparity; // of the point each pixel drew (from the depth written), NaN where none
};

struct Frames {
    Frame without;    // the asset without per-view disparity
    Frame with;       // with it (the node's default tolerance)
    Frame off;        // with it, the node's setting 0 (off)
    ImageF truth;     // the exact novel view
    ImageF disparity; // its exact disparity
};

Frames renderAt(float column, float row, int footprintSamples) {
    const GridMetadata grid = nodeGrid(kSize);
    const SyntheticScene scene = layeredScene(kSize, kSize);
    LightField lightField = makeSyntheticLightField(scene, grid);
    node::HostlessRunner runner(runnerOptions(kSize));
    node::NodeSettings settings;
    settings.footprintSamples = footprintSamples;
    auto node = makeNode(runner, settings);
    node::LightFieldSource plain(lightField);
    node::LightFieldSource withDepth(lightField, "in-memory light field with depth",
                                     exactDisparity(scene, grid));
    const node::Camera camera =
        node::captureCamera(grid, column, row, 0.05f, 100.0f, node::DepthConvention::Standard);
    const node::RunnerView view{camera, {}};
    const glm::dmat4 clipToAsset = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    const double fx = grid.focalLengthX();
    const auto draw = [&](node::AssetSource& source) {
        node::InstanceDesc desc;
        desc.asset = node->createAsset(source);
        const node::InstanceId id = node->createInstance(desc);
        const node::RunnerFrame frame = runner.render(*node, std::span(&view, 1));
        node->destroyInstance(id, runner.frame());
        Frame result{frame.colour, ImageF(kSize, kSize, 1)};
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float depth = frame.depth.data[std::size_t(y) * kSize + std::size_t(x)];
                const glm::dvec4 q = clipToAsset * glm::dvec4((x + 0.5) / kSize * 2.0 - 1.0,
                                                              (y + 0.5) / kSize * 2.0 - 1.0, depth, 1.0);
                const double z = -q.z / q.w;
                result.disparity.at(x, y) =
                    depth < 1.0f && z > 0.0 ? float(grid.spacingX * fx / z - grid.d0) : std::nanf("");
            }
        return result;
    };
    Frames frames;
    frames.without = draw(plain);
    frames.with = draw(withDepth);
    settings.viewDisparityTolerance = 0.0f;
    node->setSettings(settings);
    frames.off = draw(withDepth);
    requireCleanValidation(runner, *node);
    frames.truth = renderSyntheticView(scene, grid, column, row);
    frames.disparity = syntheticDisparity(scene, grid, column, row);
    return frames;
}

// Silhouette pixels whose drawn point lies on the surface the exact view shows there (within 0.25 px).
int onTheSurface(const Frame& frame, const ImageF& truth, const std::vector<std::uint8_t>& mask) {
    int count = 0;
    for (std::size_t i = 0; i < mask.size(); ++i)
        count += mask[i] && std::abs(frame.disparity.data[i] - truth.data[i]) < 0.25f ? 1 : 0;
    return count;
}

} // namespace

// The layered scene's views are point-sampled with hard edges: the focus scan's colours pick, at many
// silhouette pixels, a disparity between the two surfaces or the far one; the views' own disparity puts the
// ray's point on the surface the exact view shows there. (In colour the silhouettes lose about 1 dB here: the
// exact surface's bilinear view samples straddle the hard edge, where the scan's in-between disparity happens
// to match the colours better; docs/benchmarks.md, session 8. The box orbit, antialiased views and truth,
// gains 1.7 dB median.)
TEST_CASE("Per-view disparity puts silhouette pixels on the surface the exact view shows",
          "[node][gpu][view-disparity]") {
    for (const int samples : {1, 4}) {
        for (const auto& [column, row] : {std::pair{1.3f, 0.7f}, std::pair{0.4f, 1.6f}}) {
            const Frames f = renderAt(column, row, samples);
            const std::vector<std::uint8_t> edges = silhouettes(f.disparity);
            int edgeCount = 0;
            for (std::uint8_t m : edges)
                edgeCount += m;
            const int without = onTheSurface(f.without, f.disparity, edges);
            const int with = onTheSurface(f.with, f.disparity, edges);
            INFO(samples << " rays, grid position (" << column << ", " << row << "): of " << edgeCount
                         << " silhouette px, on the true surface " << without << " -> " << with
                         << "; PSNR there " << maskedPsnr(f.without.colour, f.truth, edges) << " -> "
                         << maskedPsnr(f.with.colour, f.truth, edges) << " dB, frame "
                         << interiorPsnr(f.without.colour, f.truth) << " -> "
                         << interiorPsnr(f.with.colour, f.truth) << " dB");
            REQUIRE(edgeCount > 200);
            CHECK(with > without + edgeCount / 10);
            CHECK(with > edgeCount * 9 / 10);
            // The setting off draws exactly what an asset without per-view disparity draws.
            CHECK(f.off.colour.data == f.without.colour.data);
        }
    }
}

TEST_CASE("The resident per-view disparity keeps range / 4096 for any focus range",
          "[node][view-disparity]") {
    // Stored as a half float of its place in the asset's range (ViewDisparityTexture.hpp): the bound must not
    // depend on how far the range lies from 0, which a half float of the disparity itself would.
    for (lf::FocusRange range : {lf::FocusRange{18.5f, 49.0f}, lf::FocusRange{-31.0f, -29.0f},
                                 lf::FocusRange{100.0f, 100.5f}, lf::FocusRange{-2.0f, 3.0f}}) {
        CAPTURE(range.min, range.max);
        const float bound = (range.max - range.min) / 4096.0f;
        float worst = 0.0f;
        for (int i = 0; i <= 1000; ++i) {
            const float d = range.min + (range.max - range.min) * float(i) / 1000.0f;
            const float stored = glm::unpackHalf1x16(glm::packHalf1x16(node::encodeViewDisparity(d, range)));
            worst = std::max(worst, std::abs(node::decodeViewDisparity(stored, range) - d));
        }
        CHECK(worst <= bound * 1.01f);
        // Outside the range (no geometry is −d0, beyond the far end) it lands on the range's end, as the
        // shaders' clamp did.
        CHECK(node::decodeViewDisparity(node::encodeViewDisparity(range.min - 50.0f, range), range) ==
              Approx(range.min));
        CHECK(node::decodeViewDisparity(node::encodeViewDisparity(range.max + 50.0f, range), range) ==
              Approx(range.max));
    }
}

TEST_CASE("Per-view disparity that does not fit the grid is refused naming the source",
          "[node][gpu][view-disparity]") {
    const GridMetadata grid = nodeGrid(32);
    const SyntheticScene scene = layeredScene(32, 32);
    const LightField lightField = makeSyntheticLightField(scene, grid);
    node::HostlessRunner runner(runnerOptions(32));
    auto node = makeNode(runner);
    const auto refused = [&](ViewDisparityMaps maps) {
        node::LightFieldSource source(lightField, "bad-depth-source", std::move(maps));
        return [&node, source]() mutable {
            node->createAsset(source);
        };
    };
    ViewDisparityMaps fewer = exactDisparity(scene, grid);
    fewer.maps.pop_back();
    CHECK_THROWS_WITH(refused(fewer)(),
                      Contains("bad-depth-source") && Contains("8 per-view disparity maps"));
    ViewDisparityMaps wrongSize = exactDisparity(scene, grid);
    wrongSize.maps[3] = ImageF(16, 32, 1);
    CHECK_THROWS_WITH(refused(wrongSize)(), Contains("bad-depth-source") && Contains("map 3"));
    ViewDisparityMaps notFinite = exactDisparity(scene, grid);
    notFinite.maps[5].at(2, 2) = std::numeric_limits<float>::infinity();
    CHECK_THROWS_WITH(refused(notFinite)(), Contains("not finite"));
    requireCleanValidation(runner, *node);
}

TEST_CASE("A folder's depth reaches the node's asset", "[node][gpu][view-disparity]") {
    const auto folder = std::filesystem::path(LF_TEST_TMP) / "node-folder-depth";
    std::filesystem::remove_all(folder);
    const GridMetadata grid = nodeGrid(32);
    const SyntheticScene scene = layeredScene(32, 32);
    writeLightFieldFolder(folder, makeSyntheticLightField(scene, grid));
    CHECK_FALSE(node::loadFolderSource(folder).viewDisparityMaps());
    std::vector<ImageF> depths;
    for (const ImageF& map : exactDisparity(scene, grid).maps) {
        ImageF depth = map;
        for (float& d : depth.data)
            d = float(grid.depthFromDisparity(d));
        depths.push_back(std::move(depth));
    }
    writeFolderViewDepth(folder, grid, depths);
    node::LightFieldSource source = node::loadFolderSource(folder);
    const auto maps = source.viewDisparityMaps();
    REQUIRE(maps);
    REQUIRE(maps->maps.size() == 9);
    CHECK(maps->maps[4].at(16, 16) == Approx(exactDisparity(scene, grid).maps[4].at(16, 16)).margin(1e-4));
    node::HostlessRunner runner(runnerOptions(32));
    auto node = makeNode(runner);
    const auto asset = node->createAsset(source);
    CHECK(asset->hasViewDisparity());
    CHECK(asset->memory().viewDisparity == 9u * 32u * 32u * 2u); // R16F, every view
    // A node with the per-view focus off holds only the placeholder texel.
    node::NodeSettings off;
    off.viewDisparityTolerance = 0.0f;
    auto offNode = makeNode(runner, off);
    const auto offAsset = offNode->createAsset(source);
    CHECK_FALSE(offAsset->hasViewDisparity());
    CHECK(offAsset->memory().viewDisparity == 2u);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
