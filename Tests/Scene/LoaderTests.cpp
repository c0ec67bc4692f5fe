// glTF loading: the three file layouts give the same scene; accessors, materials, textures, cameras,
// animations and the LF_light_field extension come through intact.
#include "Core/TestFiles.hpp"
#include "Scene/Camera.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/LightFieldExtension.hpp"
#include "Scene/SceneAnimation.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace lf;
using namespace lf::scene;

namespace {

void requireSameScene(const Scene& a, const Scene& b) {
    REQUIRE(a.vertices.size() == b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        REQUIRE(a.vertices[i].position == b.vertices[i].position);
        REQUIRE(a.vertices[i].uv == b.vertices[i].uv);
    }
    REQUIRE(a.indices == b.indices);
    REQUIRE(a.images.size() == b.images.size());
    for (std::size_t i = 0; i < a.images.size(); ++i)
        REQUIRE(a.images[i].rgba == b.images[i].rgba);
    REQUIRE(a.nodes.size() == b.nodes.size());
}

} // namespace

TEST_CASE("glTF external, embedded and binary layouts load to the same scene", "[scene][gltf]") {
    const auto folder = test::freshFolder("scene-layouts");
    const GltfBuilder builder = test::testScene();
    builder.write(folder / "external.gltf", GltfLayout::External);
    builder.write(folder / "embedded.gltf", GltfLayout::Embedded);
    builder.write(folder / "binary.glb", GltfLayout::Binary);
    REQUIRE(std::filesystem::exists(folder / "external.bin"));
    REQUIRE(std::filesystem::exists(folder / "external_image0.png"));

    const Scene external = loadGltf(folder / "external.gltf");
    REQUIRE(external.meshes.size() == 4);
    REQUIRE(external.materials.size() == 4);
    REQUIRE(external.textures.size() == 2);
    REQUIRE(external.images.size() == 2);
    REQUIRE(external.images[0].width == 32);
    REQUIRE(external.images[1].width == 16);
    REQUIRE(external.cameras.size() == 1);
    REQUIRE(external.rootNodes.size() == 5);
    REQUIRE(external.materials[2].alphaMode == AlphaMode::Mask);
    REQUIRE(external.materials[2].doubleSided);
    REQUIRE(external.materials[1].metallicFactor == Approx(1.0f));
    REQUIRE(external.materials[1].roughnessFactor == Approx(0.3f));
    REQUIRE(external.textures[0].nearest);
    REQUIRE(external.textures[1].clampToEdge);
    // The fence image's alpha holes survive PNG encoding and decoding.
    REQUIRE(external.images[1].pixel(0, 0)[3] == 255);
    REQUIRE(external.images[1].pixel(5, 0)[3] == 0);
    REQUIRE(external.firstCameraNode() == 4);

    requireSameScene(external, loadGltf(folder / "embedded.gltf"));
    requireSameScene(external, loadGltf(folder / "binary.glb"));
}

TEST_CASE("glTF camera node animation is sampled linearly", "[scene][gltf]") {
    const auto folder = test::freshFolder("scene-animation");
    GltfBuilder builder;
    NodeDesc camera;
    camera.name = "camera";
    camera.camera = builder.addCamera(0.8f, 0.1f);
    const int node = builder.addNode(camera);
    builder.addRoot(node);
    builder.addAnimation("walk", node, AnimatedPath::Translation, {0.0f, 2.0f},
                         {glm::vec4(0, 1, 5, 0), glm::vec4(4, 1, 1, 0)});
    const glm::quat turned = glm::angleAxis(1.0f, glm::vec3(0, 1, 0));
    builder.addAnimation("turn", node, AnimatedPath::Rotation, {0.0f, 2.0f},
                         {glm::vec4(0, 0, 0, 1), glm::vec4(turned.x, turned.y, turned.z, turned.w)});
    builder.write(folder / "walk.gltf", GltfLayout::Embedded);
    const Scene scene = loadGltf(folder / "walk.gltf");
    REQUIRE(scene.animations.size() == 2);
    REQUIRE(scene.animations[0].duration() == Approx(2.0f));

    const Camera middle = cameraOfNode(scene, node, worldTransformsAt(scene, 0, 0.5f));
    REQUIRE(middle.position().x == Approx(1.0f));
    REQUIRE(middle.position().z == Approx(4.0f));
    const Camera after = cameraOfNode(scene, node, worldTransformsAt(scene, 0, 9.0f));
    REQUIRE(after.position().x == Approx(4.0f)); // held at the last key
    // Half way through the rotation the camera has turned by half the angle about +Y.
    const Camera half = cameraOfNode(scene, node, worldTransformsAt(scene, 1, 1.0f));
    const glm::vec3 forward = -glm::vec3(half.cameraToWorld[2]);
    REQUIRE(std::atan2(-forward.x, -forward.z) == Approx(0.5f).margin(1e-4));
}

TEST_CASE("LF_light_field extension fields are read", "[scene][gltf][extension]") {
    const auto folder = test::freshFolder("scene-extension");
    std::filesystem::create_directories(folder / "assets" / "garden");
    const nlohmann::json value = {
        {"asset", "assets/garden"}, {"proxy", "box"},
        {"size", {1.5, 1.0}},       {"depth", 0.8},
        {"focus", "precomputed"},   {"options", {{"scan", "pyramid"}, {"steps", 32}}}};
    const LightFieldPlacement placement =
        parseLightFieldExtension(value, "nodes[0].extensions.LF_light_field", folder);
    REQUIRE(placement.asset == folder / "assets" / "garden");
    REQUIRE(placement.proxy == ProxyKind::Box);
    REQUIRE(placement.size == glm::vec2(1.5f, 1.0f));
    REQUIRE(placement.depth == Approx(0.8f));
    REQUIRE(placement.focus == FocusMode::Precomputed);
    REQUIRE(placement.options.at("scan") == "pyramid");
    REQUIRE(placement.options.at("steps") == "32");

    // Through the loader: the node knows its placement.
    GltfBuilder builder;
    NodeDesc node;
    node.name = "window";
    node.extensions = {{kLightFieldExtension, {{"asset", "assets/garden"}, {"size", {2, 1}}}}};
    builder.addRoot(builder.addNode(node));
    builder.requireExtension(kLightFieldExtension);
    builder.write(folder / "placed.gltf", GltfLayout::Embedded);
    const Scene scene = loadGltf(folder / "placed.gltf");
    REQUIRE(scene.lightFields.size() == 1);
    REQUIRE(scene.nodes[0].lightField == 0);
    REQUIRE(scene.lightFields[0].proxy == ProxyKind::Window);
    REQUIRE(scene.lightFields[0].focus == FocusMode::Live);
}
