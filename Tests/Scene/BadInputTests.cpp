// Bad scene input gives one lf::Error naming the file and the glTF field (must-show 4 of issue 6).
#include "Core/Error.hpp"
#include "Core/TestFiles.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/LightFieldExtension.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace lf;
using namespace lf::scene;
using Catch::Matchers::Contains;

namespace {

std::string loadError(const std::filesystem::path& file) {
    try {
        loadGltf(file);
    } catch (const Error& error) {
        return error.what();
    }
    FAIL("loading " << file << " did not fail");
    return {};
}

std::filesystem::path writeDocument(const std::filesystem::path& folder, const nlohmann::json& document) {
    const auto file = folder / "scene.gltf";
    test::writeText(file, document.dump(1));
    return file;
}

} // namespace

TEST_CASE("a missing external buffer names the file and buffers[i].uri", "[scene][errors]") {
    const auto folder = test::freshFolder("scene-bad-buffer");
    test::testScene().write(folder / "external.gltf", GltfLayout::External);
    std::filesystem::remove(folder / "external.bin");
    const std::string message = loadError(folder / "external.gltf");
    REQUIRE_THAT(message, Contains("external.gltf") && Contains("buffers[0].uri") &&
                              Contains("external.bin") && Contains("file not found"));
}

TEST_CASE("a missing or undecodable image names the file and images[i]", "[scene][errors]") {
    const auto folder = test::freshFolder("scene-bad-image");
    test::testScene().write(folder / "external.gltf", GltfLayout::External);
    std::filesystem::remove(folder / "external_image1.png");
    REQUIRE_THAT(loadError(folder / "external.gltf"),
                 Contains("external.gltf") && Contains("images[1].uri") && Contains("file not found"));

    test::testScene().write(folder / "external.gltf", GltfLayout::External);
    test::writeText(folder / "external_image0.png", "this is not a PNG");
    REQUIRE_THAT(loadError(folder / "external.gltf"),
                 Contains("external.gltf") && Contains("images[0]") && Contains("cannot decode"));
}

TEST_CASE("an unsupported required extension is named", "[scene][errors]") {
    const auto folder = test::freshFolder("scene-bad-extension");
    GltfBuilder builder = test::testScene();
    builder.requireExtension("KHR_draco_mesh_compression");
    builder.write(folder / "draco.gltf", GltfLayout::Embedded);
    REQUIRE_THAT(loadError(folder / "draco.gltf"),
                 Contains("draco.gltf") && Contains("extensionsRequired[0]") &&
                     Contains("KHR_draco_mesh_compression") && Contains("LF_light_field"));
}

namespace {

const nlohmann::json kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

nlohmann::json withSource(const nlohmann::json& source) {
    return {{"asset", "garden"}, {"size", {1, 1}}, {"source", source}};
}

} // namespace

TEST_CASE("invalid LF_light_field fields are named with their path", "[scene][errors][extension]") {
    const auto folder = test::freshFolder("scene-bad-fields");
    std::filesystem::create_directories(folder / "garden");
    struct Case {
        nlohmann::json extension;
        std::string field;
        std::string detail;
    };
    const std::vector<Case> cases{
        {{{"asset", "garden"}, {"size", {1, 1}}, {"proxy", "sphere"}}, "LF_light_field.proxy", "'sphere'"},
        {{{"asset", "garden"}, {"size", {1, -2}}}, "LF_light_field.size[1]", "positive"},
        {{{"asset", "garden"}, {"size", "big"}}, "LF_light_field.size", "[width, height]"},
        {{{"asset", "garden"}, {"size", {1, 1}}, {"focus", "auto"}}, "LF_light_field.focus", "'auto'"},
        {{{"asset", "garden"}, {"size", {1, 1}}, {"proxy", "box"}}, "LF_light_field.depth", "required"},
        {{{"asset", "garden"}, {"size", {1, 1}}, {"colour", 3}}, "LF_light_field.colour", "unknown field"},
        {{{"size", {1, 1}}}, "LF_light_field.asset", "required"},
        {{{"asset", 7}, {"size", {1, 1}}}, "LF_light_field.asset", "expected a string"},
        {{{"asset", "garden"}, {"size", {1, 1}}, {"options", {{"scan", {1, 2}}}}},
         "LF_light_field.options.scan",
         "expected a string, number or boolean"},
        {{{"asset", "no-such-asset.lfa"}, {"size", {1, 1}}}, "LF_light_field.asset", "no such file"},
        // The captured scene (issue 11): an object with the scene, the capture's rigid transform and its
        // folder.
        {withSource(3), "LF_light_field.source", "expected an object"},
        {withSource({{"transform", kIdentity}}), "LF_light_field.source.scene", "required"},
        {withSource({{"scene", "captured.glb"}}), "LF_light_field.source.transform", "required"},
        {withSource({{"scene", "missing.glb"}, {"transform", kIdentity}}), "LF_light_field.source.scene",
         "no such file"},
        {withSource({{"scene", "captured.glb"}, {"transform", {1, 0, 0}}}), "LF_light_field.source.transform",
         "16 numbers"},
        {withSource(
             {{"scene", "captured.glb"}, {"transform", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, "x", 0, 1}}}),
         "LF_light_field.source.transform[13]", "finite number"},
        {withSource(
             {{"scene", "captured.glb"}, {"transform", {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}),
         "LF_light_field.source.transform", "not a rigid transform"},
        {withSource(
             {{"scene", "captured.glb"}, {"transform", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}),
         "LF_light_field.source.transform", "not a rigid transform"},
        {withSource({{"scene", "captured.glb"}, {"transform", kIdentity}, {"capture", "garden"}}),
         "LF_light_field.source.capture", "no capture.json"},
        {withSource({{"scene", "captured.glb"}, {"transform", kIdentity}, {"capture", "elsewhere"}}),
         "LF_light_field.source.capture", "no such file"},
        {withSource({{"scene", "captured.glb"}, {"transform", kIdentity}, {"time", 2}}),
         "LF_light_field.source.time", "unknown field (fields: scene, transform, capture)"},
    };
    test::writeText(folder / "captured.glb", "a captured scene (only its existence is checked at load)");
    for (const Case& c : cases) {
        GltfBuilder builder;
        NodeDesc node;
        node.name = "window";
        node.extensions = {{kLightFieldExtension, c.extension}};
        builder.addRoot(builder.addNode(node));
        builder.useExtension(kLightFieldExtension);
        builder.write(folder / "scene.gltf", GltfLayout::Embedded);
        INFO(c.extension.dump());
        REQUIRE_THAT(loadError(folder / "scene.gltf"), Contains("scene.gltf") &&
                                                           Contains("nodes[0].extensions." + c.field) &&
                                                           Contains(c.detail));
    }
}

TEST_CASE("malformed glTF structure is named", "[scene][errors]") {
    const auto folder = test::freshFolder("scene-bad-structure");
    const nlohmann::json good = test::testScene().document(GltfLayout::Embedded, "scene");

    nlohmann::json document = good;
    document["accessors"][0]["count"] = 100000; // beyond its buffer view
    REQUIRE_THAT(loadError(writeDocument(folder, document)),
                 Contains("scene.gltf") && Contains("accessors[0]") && Contains("beyond"));

    document = good;
    document["asset"]["version"] = "1.0";
    REQUIRE_THAT(loadError(writeDocument(folder, document)), Contains("asset.version") && Contains("1.0"));

    document = good;
    document["meshes"][0]["primitives"][0]["material"] = 42;
    REQUIRE_THAT(loadError(writeDocument(folder, document)),
                 Contains("meshes[0].primitives[0].material") && Contains("42"));

    test::writeText(folder / "scene.gltf", "{ \"asset\": ");
    REQUIRE_THAT(loadError(folder / "scene.gltf"), Contains("scene.gltf") && Contains("not valid JSON"));

    REQUIRE_THAT(loadError(folder / "absent.gltf"), Contains("absent.gltf") && Contains("no such file"));

    test::testScene().write(folder / "binary.glb", GltfLayout::Binary);
    std::vector<std::uint8_t> bytes = test::readBytes(folder / "binary.glb");
    bytes.resize(bytes.size() / 2);
    test::writeBytes(folder / "binary.glb", bytes);
    REQUIRE_THAT(loadError(folder / "binary.glb"), Contains("binary.glb"));
}
