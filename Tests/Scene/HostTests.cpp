// The sample scene host: golden frames of an animated camera on lavapipe, the MP4, and bad input
// (a corrupt light field asset, a bad camera path) named by file and field.
#include "CameraPath.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/LightFieldExtension.hpp"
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
}
