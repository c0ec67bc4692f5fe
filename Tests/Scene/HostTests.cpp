// The sample scene host: golden frames of an animated camera on lavapipe, the MP4, and bad input
// (a corrupt light field asset, a bad camera path) named by file and field.
#include "Asset/LightFieldLoader.hpp"
#include "CameraPath.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/Capture.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/LightFieldExtension.hpp"
#include "Scene/SceneAnimation.hpp"
#include "SceneFixtures.hpp"
#include "SceneHost.hpp"

#include <catch2/catch.hpp>

using namespace lf;
using namespace lf::scene;
using Catch::Matchers::Contains;

namespace {

const std::filesystem::path kGolden = std::filesystem::path(LF_TEST_DATA) / "golden" / "scene";

// The test scene with its camera dollying right over one second.
GltfBuilder animatedScene() {
    GltfBuilder builder = test::testScene();
    const glm::vec3 start(0.0f, 1.6f, 3.6f);
    builder.addAnimation("dolly", 4, AnimatedPath::Translation, {0.0f, 1.0f},
                         {glm::vec4(start, 0.0f), glm::vec4(start + glm::vec3(1.2f, 0.0f, -0.6f), 0.0f)});
    return builder;
}

void requireCloseToGolden(const std::filesystem::path& actual, const std::string& name) {
    const auto golden = kGolden / (name + ".png");
    if (const char* update = std::getenv("LF_UPDATE_GOLDEN"); update && std::string(update) == "1")
        std::filesystem::copy_file(actual, golden, std::filesystem::copy_options::overwrite_existing);
    REQUIRE(std::filesystem::exists(golden));
    const double db = psnr(toFloat(loadImage(actual)), toFloat(loadImage(golden)));
    INFO(name << ": " << db << " dB against the golden image (tolerance 40 dB)");
    REQUIRE(db >= 40.0);
}

} // namespace

TEST_CASE("host renders an animated glTF camera to golden frames and an MP4", "[scene][host][golden]") {
    const auto folder = test::freshFolder("scene-host");
    animatedScene().write(folder / "animated.gltf", GltfLayout::External);
    host::HostSettings settings;
    settings.scene = folder / "animated.gltf";
    settings.out = folder / "out";
    settings.width = 96;
    settings.height = 64;
    settings.frames = 3;
    settings.fps = 3;
    settings.stills = {0, 2};
    settings.timingsJson = folder / "out" / "timings.json";
    settings.device = test::testContextOptions();
    const host::HostResult result = host::runHost(settings);
    REQUIRE(result.frames == 3);
    REQUIRE(result.validationMessages == 0);
    REQUIRE(result.stills.size() == 2);
    REQUIRE(std::filesystem::file_size(result.video) > 1000);
    REQUIRE(std::filesystem::exists(folder / "out" / "timings.json"));
    REQUIRE_THAT(result.timingTable, Contains("opaque (gpu)") && Contains("video encode"));
    requireCloseToGolden(result.stills[0], "host_frame_0000");
    requireCloseToGolden(result.stills[1], "host_frame_0002");
    // The camera moved: the first and last frames differ.
    REQUIRE(psnr(toFloat(loadImage(result.stills[0])), toFloat(loadImage(result.stills[1]))) < 25.0);
}

TEST_CASE("a corrupt light field asset names the glTF file, the field and the asset",
          "[scene][host][errors]") {
    const auto folder = test::freshFolder("scene-host-corrupt");
    std::filesystem::create_directories(folder / "broken");
    test::writeText(folder / "broken" / "lightfield.json", "{ \"columns\": ");
    test::writeText(folder / "broken" / "0_0.png", "not a png");
    GltfBuilder builder = test::testScene();
    NodeDesc node;
    node.name = "window";
    node.extensions = {{kLightFieldExtension, {{"asset", "broken"}, {"size", {1, 1}}}}};
    builder.addRoot(builder.addNode(node));
    builder.useExtension(kLightFieldExtension);
    builder.write(folder / "scene.gltf", GltfLayout::Embedded);
    host::HostSettings settings;
    settings.scene = folder / "scene.gltf";
    settings.out = folder / "out";
    settings.frames = 1;
    settings.noVideo = true;
    REQUIRE_THROWS_WITH(host::runHost(settings), Contains("scene.gltf") &&
                                                     Contains("nodes[5].extensions.LF_light_field.asset") &&
                                                     Contains("broken"));
}

namespace {

// Runs the host on a scene whose one placement has `options`: the error must name the file, the option's
// field and `message`.
void requireOptionError(const char* folderName, const nlohmann::json& options, const std::string& option,
                        const std::string& message) {
    const auto folder = test::freshFolder(folderName);
    std::filesystem::create_directories(folder / "lf");
    GltfBuilder builder = test::testScene();
    NodeDesc node;
    node.name = "window";
    node.extensions = {{kLightFieldExtension, {{"asset", "lf"}, {"size", {1, 1}}, {"options", options}}}};
    builder.addRoot(builder.addNode(node));
    builder.useExtension(kLightFieldExtension);
    builder.write(folder / "scene.gltf", GltfLayout::Embedded);
    host::HostSettings settings;
    settings.scene = folder / "scene.gltf";
    settings.out = folder / "out";
    settings.frames = 1;
    settings.noVideo = true;
    REQUIRE_THROWS_WITH(host::runHost(settings),
                        Contains("scene.gltf") &&
                            Contains("nodes[5].extensions.LF_light_field.options." + option) &&
                            Contains(message));
}

} // namespace

TEST_CASE("a bad depth_mode option names the glTF file and the option", "[scene][host][errors]") {
    requireOptionError("scene-host-depth-mode", {{"depth_mode", "behind"}}, "depth_mode",
                       "'behind' is not a depth mode (exact, proxy, none)");
}

TEST_CASE("a temporal_follow_steps option out of 0..16 names the glTF file and the option",
          "[scene][host][errors]") {
    requireOptionError("scene-host-follow-steps", {{"temporal_follow_steps", 17}}, "temporal_follow_steps",
                       "'17' is not a number in 0..16");
}

TEST_CASE("a footprint_samples option other than 1, 4 or 16 names the glTF file and the option",
          "[scene][host][errors]") {
    requireOptionError("scene-host-footprint-samples", {{"footprint_samples", 2}}, "footprint_samples",
                       "expected 1, 4 or 16 (rays per pixel), got 2");
}

TEST_CASE("camera paths read and reject bad fields by name", "[scene][host][errors]") {
    const auto folder = test::freshFolder("scene-host-path");
    test::writeText(folder / "path.json", R"({"yfov_degrees": 60, "keys": [
        {"time": 0, "position": [0, 1, 5], "target": [0, 1, 0]},
        {"time": 2, "position": [4, 1, 5], "target": [0, 1, 0]}]})");
    const host::CameraPath path = host::jsonCameraPath(folder / "path.json");
    REQUIRE(path.duration == Approx(2.0f));
    REQUIRE(path.at(1.0f, {}).position().x == Approx(2.0f));
    REQUIRE(path.at(1.0f, {}).yfov == Approx(glm::radians(60.0f)));

    test::writeText(folder / "bad.json", R"({"keys": [
        {"time": 1, "position": [0, 1, 5], "target": [0, 1, 0]},
        {"time": 1, "position": [4, 1, 5], "target": [0, 1, 0]}]})");
    REQUIRE_THROWS_WITH(host::jsonCameraPath(folder / "bad.json"),
                        Contains("bad.json") && Contains("keys[1].time"));
    test::writeText(folder / "bad.json",
                    R"({"keys": [{"time": 0, "position": [0, 1], "target": [0, 1, 0]}]})");
    REQUIRE_THROWS_WITH(host::jsonCameraPath(folder / "bad.json"), Contains("keys[0].position"));
    test::writeText(folder / "bad.json", R"({"keys": [], "speed": 3})");
    REQUIRE_THROWS_WITH(host::jsonCameraPath(folder / "bad.json"), Contains("bad.json"));

    // Frame rate, clip planes and keys: malformed or out of range, each named (issue 11 must-show 6).
    const std::string key = R"({"time": 0, "position": [0, 1, 5], "target": [0, 1, 0]})";
    const std::pair<std::string, std::string> cases[] = {
        {R"({"fps": 0, "keys": [)" + key + "]}", "fps"},
        {R"({"fps": "24", "keys": [)" + key + "]}", "fps"},
        {R"({"fps": 1e39, "keys": [)" + key + "]}", "fps"},
        {R"({"znear": -1, "keys": [)" + key + "]}", "znear"},
        {R"({"znear": 10, "zfar": 5, "keys": [)" + key + "]}", "zfar"},
        {R"({"yfov_degrees": 180, "keys": [)" + key + "]}", "yfov_degrees"},
        {R"({"keys": [{"time": 0, "position": [0, 1, 5], "target": [0, 9, 5]}]})", "keys[0].target"},
        {R"({"keys": [{"time": 0, "position": [0, 1, 1e39], "target": [0, 1, 0]}]})", "keys[0].position[2]"},
        {R"({"keys": [{"time": "soon", "position": [0, 1, 5], "target": [0, 1, 0]}]})", "keys[0].time"},
        {R"({"keys": [{"time": 0, "position": [0, 1, 5], "target": [0, 1, 0], "roll": 3}]})", "keys[0].roll"},
        {R"({"keys": [3]})", "keys[0].time"},
        {R"({"keys": []})", "keys: expected a non-empty array"},
        {R"({"speed": 3, "keys": [)" + key + "]}", "speed: unknown field"},
        {R"([1, 2])", "top level"},
        {"not json", "not valid JSON"},
    };
    for (const auto& [text, field] : cases) {
        INFO(text);
        test::writeText(folder / "bad.json", text);
        REQUIRE_THROWS_WITH(host::jsonCameraPath(folder / "bad.json"),
                            Contains("bad.json") && Contains(field));
    }

    // The frame rate and clip planes are kept, and a path written back reads the same.
    test::writeText(folder / "path.json", R"({"fps": 24, "znear": 0.5, "zfar": 900, "keys": [
        {"time": 0, "position": [0, 1, 5], "target": [0, 1, 0]},
        {"time": 2, "position": [4, 1, 5], "target": [0, 1, 0]}]})");
    const host::PathKeys keys = host::readCameraPath(folder / "path.json");
    REQUIRE(keys.fps == Approx(24.0f));
    host::writeCameraPath(folder / "again.json", keys);
    const host::CameraPath again = host::jsonCameraPath(folder / "again.json");
    REQUIRE(again.fps == Approx(24.0f));
    REQUIRE(again.at(1.0f, {}).znear == Approx(0.5f));
    REQUIRE(again.at(1.0f, {}).zfar == Approx(900.0f));
    REQUIRE(again.at(1.0f, {}).position().x == Approx(2.0f));
}

TEST_CASE("host draws a placed light field through the node, depth-tested (golden)",
          "[scene][host][golden][node]") {
    const auto folder = test::freshFolder("scene-host-node");
    // A small light field of the test scene, captured with the project's own capture.
    test::testScene().write(folder / "captured.glb", GltfLayout::Binary);
    const Scene captured = loadGltf(folder / "captured.glb");
    {
        gpu::Context context(test::testContextOptions());
        CaptureSettings capture;
        capture.columns = capture.rows = 3;
        capture.width = 48; // square views: equal spacing in both axes (Eq. 3.16-3.18)
        capture.height = 48;
        capture.supersample = 1;
        capture.overlapFraction = 0.95;
        capture.reference =
            cameraOfNode(captured, captured.firstCameraNode(), worldTransformsAt(captured, -1, 0.0f));
        const CaptureReport report = captureLightField(context, captured, capture, folder / "capture");
        REQUIRE(report.grid.focusRange->min > 0.0f);
        test::requireNoValidationErrors(context);
    }
    const LightField lightField = loadLightField(folder / "capture" / "lightfield");
    const glm::vec2 extent(float(lightField.grid.spacingX * 2), float(lightField.grid.spacingY * 2));

    // A scene with the window 2 m in front of its camera and a red occluder half covering it, closer.
    GltfBuilder builder;
    MaterialDesc red{"red", glm::vec4(0.8f, 0.1f, 0.1f, 1.0f)};
    test::addMesh(builder, "occluder", box(glm::vec3(0.4f * extent.x, 2.0f * extent.y, 0.01f)),
                  builder.addMaterial(red), glm::vec3(0.3f * extent.x, 0.0f, -1.0f));
    NodeDesc window;
    window.name = "window";
    window.translation = glm::vec3(0.0f, 0.0f, -2.0f);
    window.extensions = {
        {kLightFieldExtension, {{"asset", "capture/lightfield"}, {"size", {extent.x, extent.y}}}}};
    builder.addRoot(builder.addNode(window));
    NodeDesc camera;
    camera.name = "camera";
    camera.camera = builder.addCamera(2.0f * std::atan(extent.y * 0.75f / 2.0f), 0.05f, 100.0f);
    builder.addRoot(builder.addNode(camera));
    builder.useExtension(kLightFieldExtension);
    builder.write(folder / "placed.gltf", GltfLayout::Embedded);

    host::HostSettings settings;
    settings.scene = folder / "placed.gltf";
    settings.out = folder / "out";
    settings.width = 96;
    settings.height = 64;
    settings.frames = 1;
    settings.stills = {0};
    settings.noVideo = true;
    settings.device = test::testContextOptions();
    const host::HostResult result = host::runHost(settings);
    REQUIRE(result.validationMessages == 0);
    REQUIRE_THAT(result.lightFields, Contains("1 drawn by the render-graph node"));
    requireCloseToGolden(result.stills[0], "host_light_field");

    const ImageRGBA8 frame = loadImage(result.stills[0]);
    settings.lightFields = false;
    settings.out = folder / "out-opaque";
    const ImageRGBA8 opaque = loadImage(host::runHost(settings).stills[0]);
    // Left of the occluder the window shows the light field (not the background); the occluder, nearer,
    // stays red in front of it.
    const std::uint8_t* left = frame.pixel(30, 32);
    const std::uint8_t* leftOpaque = opaque.pixel(30, 32);
    REQUIRE(std::abs(int(left[0]) - int(leftOpaque[0])) + std::abs(int(left[2]) - int(leftOpaque[2])) > 30);
    const std::uint8_t* occluder = frame.pixel(60, 32);
    REQUIRE(occluder[0] > 120);
    REQUIRE(occluder[1] < 60);
}
