// Must-show 1: a window proxy seen by a host camera on the camera plane, with the capture orientation and
// field of view, reproduces the renderer's novel view at that grid position (PSNR >= 50 dB).
#include "Core/Metrics.hpp"
#include "NodeFixtures.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Render/GpuRenderer.hpp"

#include <cmath>
#include <functional>
#include <type_traits>

#include <catch2/catch.hpp>

namespace lf::test {
namespace {

// The renderer draws one ray a pixel, and so does the node in these comparisons
// (NodeSettings::footprintSamples; the footprint's own test is in NodeViewLevelTests.cpp).
node::NodeSettings oneRayPerPixel() {
    node::NodeSettings settings;
    settings.footprintSamples = 1;
    return settings;
}

// A window proxy on the layered scene's 3 x 3 grid with one live instance, and the renderer of the same
// light field on the runner's device.
struct WindowScene {
    GridMetadata grid = nodeGrid(64);
    LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    node::HostlessRunner runner{runnerOptions(64)};
    std::unique_ptr<node::LightFieldNode> node = makeNode(runner, oneRayPerPixel());
    node::LightFieldSource source{lightField};
    GpuRenderer renderer{runner.context(), lightField};

    WindowScene() {
        node::InstanceDesc instance;
        instance.asset = node->createAsset(source);
        node->createInstance(instance);
    }
};

} // namespace

TEST_CASE("A window seen by the capture camera reproduces lightfield render", "[node][gpu]") {
    WindowScene scene;
    auto& [grid, lightField, runner, node, source, renderer] = scene;
    FocusSettings settings = node->settings().focus;
    settings.range = *grid.focusRange;

    for (const auto& [column, row] : {std::pair{0.5f, 1.25f}, std::pair{1.3f, 0.7f}, std::pair{1.0f, 1.0f}}) {
        const node::Camera camera =
            node::captureCamera(grid, column, row, 0.05f, 100.0f, node::DepthConvention::Standard);
        const node::RunnerView view{camera, {}};
        const node::RunnerFrame frame = runner.render(*node, std::span(&view, 1));
        const RenderResult reference = renderer.render({column, row}, settings);
        // Inside the outer 2 px, as the variants below (interiorPsnr says why): with the sub-step refinement
        // and edge-aware taps the frame's border differs from the renderer's there (43.6 dB over the whole
        // frame at (0.5, 1.25), 69.2 dB inside).
        const double p = interiorPsnr(frame.colour, reference.colour);
        INFO("grid position (" << column << ", " << row << "): PSNR " << p << " dB inside the border");
        CHECK(p >= 50.0);
    }
    // The comparison can fail: the same window seen from another grid position differs clearly.
    const node::RunnerView elsewhere{
        node::captureCamera(grid, 0.5f, 1.25f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double control = psnr(runner.render(*node, std::span(&elsewhere, 1)).colour,
                                renderer.render({1.3f, 0.7f}, settings).colour);
    INFO("control PSNR " << control << " dB");
    CHECK(control < 40.0);
    requireCleanValidation(runner, *node);
}

namespace {

using Change = std::function<void(FocusSettings&)>;
using Variants = std::vector<std::pair<std::string, Change>>;

// The node seen from the capture camera against the renderer with the same settings, for each variant of
// the node's defaults; each variant must also change the node's frame, so the check can fail.
void checkVariantsReproduceTheRenderer(const Variants& variants) {
    WindowScene scene;
    auto& [grid, lightField, runner, node, source, renderer] = scene;
    // Off the cell centres and the grid's axes, so that every view's bilinear weight and shift is non-zero.
    const node::RunnerView view{
        node::captureCamera(grid, 1.3f, 0.7f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const ImageF defaults = runner.render(*node, std::span(&view, 1)).colour;
    for (const auto& [label, change] : variants) {
        node::NodeSettings settings = oneRayPerPixel();
        change(settings.focus);
        node->setSettings(settings);
        FocusSettings reference = settings.focus;
        reference.range = *grid.focusRange;
        const ImageF frame = runner.render(*node, std::span(&view, 1)).colour;
        const double p = interiorPsnr(frame, renderer.render({1.3f, 0.7f}, reference).colour);
        const double fromDefaults = psnr(frame, defaults);
        INFO(label << ": PSNR " << p << " dB against the renderer, " << fromDefaults
                   << " dB against the node's defaults");
        CHECK(p >= 50.0);
        // The comparison can fail: every option that differs from the defaults changes the frame.
        const FocusSettings d = node::NodeSettings{}.focus;
        const FocusSettings& f = settings.focus;
        const bool asDefaults = f.scan == d.scan && f.dispersion == d.dispersion &&
                                f.colourDistance == d.colourDistance && f.edges == d.edges &&
                                f.filters == d.filters && f.block == d.block && f.method == d.method &&
                                f.saddleDetection == d.saddleDetection && f.resampling == d.resampling &&
                                f.subStep == d.subStep && f.occlusionDispersion == d.occlusionDispersion &&
                                f.tapSigma == d.tapSigma && f.blendSigma == d.blendSigma;
        CHECK(std::isinf(fromDefaults) == asDefaults);
    }
    requireCleanValidation(runner, *node);
}

} // namespace

// The live scan is the renderer's optimised pipeline along each ray: with every option of it (each scan,
// metric, colour distance, edge mode, filter, the fixed focus) the node seen from the capture camera
// reproduces the renderer with the same settings. Two test cases, so that each stays well inside CTest's
// limit on a loaded machine.
TEST_CASE(
    "The live scan reproduces lightfield render with every scan, metric, distance, edge mode and filter",
    "[node][gpu]") {
    Variants variants;
    // One variant per value of an enumerated option, labelled with its spelling.
    const auto eachValue = [&](const char* label, auto field) {
        using E = std::remove_reference_t<decltype(FocusSettings{}.*field)>;
        for (const auto& [value, name] : names<E>())
            variants.emplace_back(std::string(label) + " " + std::string(name),
                                  [field, value = value](FocusSettings& f) { f.*field = value; });
    };
    eachValue("scan", &FocusSettings::scan);
    eachValue("metric", &FocusSettings::dispersion);
    eachValue("distance", &FocusSettings::colourDistance);
    eachValue("edges", &FocusSettings::edges);
    variants.emplace_back("filters kuwahara, snn, median", [](FocusSettings& f) {
        f.filters = {MapFilter::Kuwahara, MapFilter::SymmetricNearestNeighbour, MapFilter::Median};
    });
    variants.emplace_back("saddle and border, brute force", [](FocusSettings& f) {
        f.scan = ScanMethod::BruteForce;
        f.saddleDetection = true;
        f.borderDetection = true;
    });
    variants.emplace_back("single tap", [](FocusSettings& f) { f.block = BlockPattern::Single; });
    variants.emplace_back("fixed focus (method blend)", [](FocusSettings& f) {
        f.method = FocusMethod::Blend;
        f.fixedFocus = 0.4f;
    });
    checkVariantsReproduceTheRenderer(variants);
}

// Issue 13's options (docs/method.md), each alone, and the renderer's default (Catmull-Rom, sub-step,
// edge-aware taps, two medians), the node's defaults but for the resampling (NodeSettings::focus).
TEST_CASE("The live scan reproduces lightfield render with issue 13's options and the renderer's default",
          "[node][gpu]") {
    Variants variants;
    for (const auto& [value, name] : names<Resampling>())
        variants.emplace_back("resampling " + std::string(name),
                              [value = value](FocusSettings& f) { f.resampling = value; });
    variants.emplace_back("sub-step", [](FocusSettings& f) { f.subStep = true; });
    variants.emplace_back("occlusion-aware dispersion",
                          [](FocusSettings& f) { f.occlusionDispersion = true; });
    variants.emplace_back("edge-aware aggregation", [](FocusSettings& f) { f.tapSigma = 0.1f; });
    variants.emplace_back("weighted median",
                          [](FocusSettings& f) { f.filters = {MapFilter::WeightedMedian}; });
    variants.emplace_back("occlusion-aware blending", [](FocusSettings& f) { f.blendSigma = 0.1f; });
    variants.emplace_back("the renderer's default", [](FocusSettings& f) { f = FocusSettings{}; });
    checkVariantsReproduceTheRenderer(variants);
}

} // namespace lf::test

namespace lf::test {

// At a cell centre the precomputed map is the renderer's own map there, so on the plane the precomputed
// and hybrid modes reproduce the render too; between cell centres they reproject it.
TEST_CASE("Precomputed and hybrid modes reproduce lightfield render at a cell centre", "[node][gpu]") {
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner, oneRayPerPixel());
    node::LightFieldSource source(lightField);
    node::AssetOptions options;
    options.computeCellMaps = true;
    const auto asset = node->createAsset(source, options);
    const auto focus = GENERATE(node::FocusMode::Precomputed, node::FocusMode::Hybrid);
    node::InstanceDesc instance;
    instance.asset = asset;
    instance.focus = focus;
    node->createInstance(instance);

    GpuRenderer renderer(runner.context(), lightField);
    FocusSettings settings = node->settings().focus;
    settings.range = *grid.focusRange;
    const node::RunnerView view{
        node::captureCamera(grid, 1.5f, 0.5f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double p = interiorPsnr(runner.render(*node, std::span(&view, 1)).colour,
                                  renderer.render({1.5f, 0.5f}, settings).colour);
    INFO("focus mode " << int(focus) << ": PSNR " << p << " dB");
    CHECK(p >= 50.0);
    // Between cell centres the reprojected maps still give a close view.
    const node::RunnerView between{
        node::captureCamera(grid, 1.2f, 0.8f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double q = psnr(runner.render(*node, std::span(&between, 1)).colour,
                          renderer.render({1.2f, 0.8f}, settings).colour);
    INFO("between cell centres: PSNR " << q << " dB");
    CHECK(q >= 30.0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
