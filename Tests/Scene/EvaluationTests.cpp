// The in-scene evaluation (lightfield-scene-eval's library, Samples/SceneHost/PathEvaluation): a captured
// light field placed in a host scene with its source, scored along a generated and a JSON camera path, and
// bad input named by file and field.
#include "Core/Error.hpp"
#include "Core/TestFiles.hpp"
#include "EvaluationReport.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "InSceneTruth.hpp"
#include "PathEvaluation.hpp"
#include "Scene/CaptureVisibility.hpp"
#include "Scene/LightFieldExtension.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace lf;
using namespace lf::scene;
using Catch::Matchers::Contains;

namespace {

// A host scene with the captured test scene's light field as a window, moved and scaled by 2, its source
// named (or not).
std::filesystem::path placedScene(const std::filesystem::path& folder, const CaptureReport& report,
                                  bool withSource) {
    const CaptureVisibility capture(folder / "capture");
    nlohmann::json transform = nlohmann::json::array();
    for (int i = 0; i < 16; ++i)
        transform.push_back(capture.assetToWorld()[i / 4][i % 4]);
    const float extent = float(report.grid.spacingX * 2.0);
    nlohmann::json extension = {{"asset", "capture/lightfield"}, {"size", {2.0f * extent, 2.0f * extent}}};
    if (withSource)
        extension["source"] = {{"scene", "captured.glb"}, {"transform", transform}, {"capture", "capture"}};
    GltfBuilder builder;
    NodeDesc window;
    window.name = "window";
    window.translation = glm::vec3(3.0f, 1.0f, -4.0f);
    window.rotation = glm::angleAxis(0.4f, glm::vec3(0, 1, 0));
    window.extensions = {{kLightFieldExtension, extension}};
    builder.addRoot(builder.addNode(window));
    builder.useExtension(kLightFieldExtension);
    const std::filesystem::path file = folder / (withSource ? "placed.gltf" : "unsourced.gltf");
    builder.write(file, GltfLayout::Embedded);
    return file;
}

// The test scene captured into a fresh `folder` and placed with its source (placed.gltf) and without it
// (unsourced.gltf); settings to evaluate one of them at 32 x 32.
host::EvaluationSettings capturedPlacement(const std::filesystem::path& folder, bool withSource) {
    CaptureReport report;
    {
        gpu::Context context(test::testContextOptions());
        report = test::captureTestScene(context, folder);
    }
    host::EvaluationSettings settings;
    const std::filesystem::path sourced = placedScene(folder, report, true); // written either way
    settings.scene = withSource ? sourced : placedScene(folder, report, false);
    settings.paths = {"dolly"};
    settings.width = settings.height = 32;
    settings.device = test::testContextOptions();
    return settings;
}

// A summary figure by name; fails the test where the summary has no such figure.
double figureOf(const host::Summary& summary, const std::string& name) {
    for (const auto& [key, value] : summary)
        if (key == name)
            return value;
    FAIL("no figure " << name);
    return 0.0;
}

// A frame of `covered` pixels (of 128 x 128) that took `gpuMs`.
host::FrameMetrics timedFrame(std::size_t covered, double gpuMs) {
    host::FrameMetrics frame;
    frame.pixels = 16384;
    frame.covered = covered;
    frame.gpuMs = gpuMs;
    return frame;
}

} // namespace

TEST_CASE("the in-scene evaluation scores a placement along a dolly and a JSON path", "[scene][eval][gpu]") {
    const auto folder = test::freshFolder("scene-eval");
    host::EvaluationSettings settings = capturedPlacement(folder, true);
    settings.generated.duration = 2.0f;
    settings.generated.fps = 1.0f;
    settings.writePaths = folder / "paths";
    const host::EvaluationResult result = host::evaluateScene(settings);
    REQUIRE(result.validationMessages == 0);
    REQUIRE(result.seenDecided);
    REQUIRE(result.supersample == host::InSceneTruth::kDefaultSupersample);
    REQUIRE(result.paths.size() == 1);
    const host::PathResult& dolly = result.paths[0];
    REQUIRE(dolly.frames.size() == 3);
    // 0.2 grid widths in front of the window with a 40 degree field of view, the window fills the frame and
    // the grid saw nearly all of it; 10 widths away it covers a few pixels.
    const host::FrameMetrics& near = dolly.frames.front();
    REQUIRE(near.covered == near.pixels);
    REQUIRE(near.seen > near.covered * 9 / 10);
    REQUIRE(near.psnrSeen > 20.0); // 32 x 32 of 48 x 48 views: minified, not sharp
    REQUIRE(near.ssimSeen > 0.8);
    REQUIRE(std::isnan(near.temporal)); // no previous frame
    const host::FrameMetrics& far = dolly.frames.back();
    REQUIRE(far.covered > 0);
    REQUIRE(far.covered < far.pixels / 10);
    REQUIRE(far.seen <= far.covered);
    REQUIRE(std::isfinite(far.temporal));
    REQUIRE(far.temporal >= 0.0);
    // The camera dollied straight back along the window's axis (its +Z, turned by the node's rotation).
    const glm::vec3 axis = glm::angleAxis(0.4f, glm::vec3(0, 1, 0)) * glm::vec3(0, 0, 1);
    REQUIRE(glm::dot(glm::normalize(far.position - near.position), axis) == Approx(1.0f).margin(1e-4));

    // The generated path written as a camera path file replays the same frames.
    REQUIRE(std::filesystem::exists(folder / "paths" / "dolly.json"));
    settings.paths = {(folder / "paths" / "dolly.json").string()};
    settings.writePaths.reset();
    const host::EvaluationResult replay = host::evaluateScene(settings);
    REQUIRE(replay.paths[0].name == "dolly");
    REQUIRE(replay.paths[0].frames.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        REQUIRE(replay.paths[0].frames[i].covered == dolly.frames[i].covered);
        REQUIRE(replay.paths[0].frames[i].psnrSeen == Approx(dolly.frames[i].psnrSeen).margin(0.05));
    }

    // The window out of sight (behind the camera, 90 degrees off the view axis, seen from behind): no pixel
    // is covered, and the node's time there is what an idle instance costs (issue 11 must-show 4).
    settings.paths = {"away"};
    settings.generated.duration = 5.0f; // 6 frames: two on each leg
    settings.timingRuns = 2;            // a frame's GPU time: the least of two runs
    const host::EvaluationResult away = host::evaluateScene(settings);
    settings.timingRuns = 1;
    REQUIRE(away.paths[0].frames.size() == 6);
    for (const host::FrameMetrics& frame : away.paths[0].frames) {
        INFO("frame " << frame.index);
        REQUIRE(frame.covered == 0);
        REQUIRE(std::isnan(frame.psnrCovered));
        REQUIRE(std::isfinite(frame.gpuMs));
    }
    const host::Summary awaySummary = host::summarise(away.paths[0]);
    const auto figure = [&](const std::string& name) {
        return figureOf(awaySummary, name);
    };
    REQUIRE(figure("uncovered_frames") == 6.0);
    REQUIRE(figure("gpu_ms_uncovered_max") >= figure("gpu_ms_uncovered_median"));
    REQUIRE(std::isnan(figure("ms_per_covered_mpx_median")));
    settings.generated.duration = 2.0f;

    // The summary and its goals, the JSON.
    const host::Summary summary = host::summarise(dolly);
    REQUIRE(summary.front().first == "frames");
    const auto goals = host::checkRequirements(result, {host::parseRequirement("psnr_seen_median>=20"),
                                                        host::parseRequirement("psnr_seen_median<=20")});
    REQUIRE(goals.size() == 2);
    REQUIRE(goals[0].met);
    REQUIRE_FALSE(goals[1].met);
    host::writeEvaluationJson(folder / "eval.json", result, goals);
    const nlohmann::json json = nlohmann::json::parse(test::readBytes(folder / "eval.json"));
    REQUIRE(json["paths"][0]["frames"].size() == 3);
    REQUIRE(json["paths"][0]["frames"][0]["temporal_error"].is_null());
    REQUIRE(json["all_met"] == false);
    host::writeEvaluationPlot(folder / "dolly.png", dolly);
    REQUIRE(std::filesystem::file_size(folder / "dolly.png") > 1000);
}

TEST_CASE("the evaluation splits a path's GPU time into a fixed cost and a rate per covered pixel",
          "[scene][eval]") {
    const auto fixedAndRate = [](std::size_t covered) {
        return 0.9 + 0.0037 * double(covered);
    };
    host::PathResult path;
    // 0.9 ms a frame plus 3.7 us a covered pixel, along a dolly from the whole frame to 324 px; an uncovered
    // frame's time is not the instance's cost of its pixels and stays out of the fit.
    for (const std::size_t covered : {16384u, 9604u, 3600u, 1296u, 576u, 324u})
        path.frames.push_back(timedFrame(covered, fixedAndRate(covered)));
    path.frames.push_back(timedFrame(0, 0.2));
    host::CostFit fit = host::fitCost(path);
    REQUIRE(fit.fixedMs == Approx(0.9).epsilon(1e-9));
    REQUIRE(fit.msPerPixel == Approx(0.0037).epsilon(1e-9));
    const host::Summary summary = host::summarise(path);
    REQUIRE(figureOf(summary, "gpu_ms_fixed") == Approx(0.9).epsilon(1e-9));
    REQUIRE(figureOf(summary, "gpu_us_per_covered_px") == Approx(3.7).epsilon(1e-9));
    // Each frame counts alike: the least frame, half as dear again, shows as fixed cost; the rate the others
    // set moves by less than a tenth.
    path.frames[5].gpuMs *= 1.5;
    fit = host::fitCost(path);
    REQUIRE(fit.fixedMs > 1.2);
    REQUIRE(fit.msPerPixel == Approx(0.0037).epsilon(0.1));
    // Coverage that hardly changes (a sweep) cannot tell the two apart.
    host::PathResult sweep;
    for (const std::size_t covered : {13000u, 12444u, 13924u})
        sweep.frames.push_back(timedFrame(covered, fixedAndRate(covered)));
    fit = host::fitCost(sweep);
    REQUIRE(std::isnan(fit.fixedMs));
    REQUIRE(std::isnan(fit.msPerPixel));
}

TEST_CASE("the evaluation's bad input names the file and the field", "[scene][eval][errors]") {
    const auto folder = test::freshFolder("scene-eval-errors");
    host::EvaluationSettings settings = capturedPlacement(folder, false);
    REQUIRE_THROWS_WITH(host::evaluateScene(settings),
                        Contains("unsourced.gltf") && Contains("nodes[0].extensions.LF_light_field.source") &&
                            Contains("required for the in-scene evaluation"));

    settings.scene = folder / "placed.gltf";
    settings.paths = {"spiral"};
    REQUIRE_THROWS_WITH(host::evaluateScene(settings),
                        Contains("'spiral'") && Contains("dolly, sweep, orbit"));
    test::writeText(folder / "path.json", R"({"fps": -3, "keys": []})");
    settings.paths = {(folder / "path.json").string()};
    REQUIRE_THROWS_WITH(host::evaluateScene(settings), Contains("path.json") && Contains("fps"));
    settings.paths = {"orbit"};
    settings.anchor = 3;
    REQUIRE_THROWS_WITH(host::evaluateScene(settings), Contains("placement 3 does not exist"));
    settings.anchor = 0;
    settings.generated.fps = 0.0f;
    REQUIRE_THROWS_WITH(host::evaluateScene(settings), Contains("frame rate"));
    settings.generated.fps = 24.0f;
    settings.timingRuns = 0;
    REQUIRE_THROWS_WITH(host::evaluateScene(settings), Contains("timing runs 0"));
    settings.timingRuns = 1;
    settings.width = 4;
    REQUIRE_THROWS_WITH(host::evaluateScene(settings), Contains("frame size"));

    // A capture that is not the asset's: another grid.
    settings.width = 32;
    nlohmann::json capture = nlohmann::json::parse(test::readBytes(folder / "capture" / "capture.json"));
    capture["spacing"][0] = capture["spacing"][0].get<double>() * 2.0;
    test::writeText(folder / "capture" / "capture.json", capture.dump());
    REQUIRE_THROWS_WITH(host::evaluateScene(settings),
                        Contains("LF_light_field.source") && Contains("is not the asset's"));

    REQUIRE_THROWS_WITH(host::parseRequirement("psnr>=3"),
                        Contains("no figure named 'psnr'") && Contains("psnr_seen_median"));
    REQUIRE_THROWS_WITH(host::parseRequirement("psnr_seen_min=3"), Contains("NAME>=VALUE"));
    REQUIRE_THROWS_WITH(host::parseRequirement("psnr_seen_min>=abc"), Contains("'abc' is not a number"));
}
