#pragma once
// A tiny glTF scene written by the tests themselves (GltfBuilder): a checker-textured floor, a metallic
// sphere, an alpha-masked double-sided fence, a back-facing quad that culling must hide, and a camera.
#include "Core/Image.hpp"
#include "Gpu/Context.hpp"
#include "Scene/Capture.hpp"
#include "Scene/GltfBuilder.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/MeshShapes.hpp"
#include "Scene/SceneAnimation.hpp"

#include <glm/gtc/quaternion.hpp>

namespace lf::test {

inline ImageRGBA8 checker(int size, int cells, glm::u8vec3 a, glm::u8vec3 b) {
    ImageRGBA8 image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool odd = ((x * cells / size) + (y * cells / size)) % 2 != 0;
            const glm::u8vec3 c = odd ? a : b;
            std::uint8_t* p = image.pixel(x, y);
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = 255;
        }
    return image;
}

// Vertical bars with alpha 0 between them.
inline ImageRGBA8 fence(int size) {
    ImageRGBA8 image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = 240;
            p[1] = 200;
            p[2] = 60;
            p[3] = (x * 4 / size) % 2 == 0 ? 255 : 0;
        }
    return image;
}

inline void addMesh(scene::GltfBuilder& builder, const std::string& name, const scene::MeshData& mesh,
                    int material, glm::vec3 translation, glm::quat rotation = glm::quat(1, 0, 0, 0)) {
    const int index = builder.addMesh(name, mesh.vertices, mesh.indices, material);
    scene::NodeDesc node;
    node.name = name;
    node.mesh = index;
    node.translation = translation;
    node.rotation = rotation;
    builder.addRoot(builder.addNode(node));
}

inline scene::GltfBuilder testScene() {
    using namespace scene;
    GltfBuilder builder;
    const int floorImage = builder.addImage(checker(32, 8, {200, 200, 200}, {60, 90, 140}), "floor");
    const int fenceImage = builder.addImage(fence(16), "fence");
    MaterialDesc floor{"floor", glm::vec4(1.0f), builder.addTexture(floorImage, true)};
    MaterialDesc metal{"metal", glm::vec4(0.9f, 0.3f, 0.2f, 1.0f), -1, 1.0f, 0.3f};
    MaterialDesc bars{"fence", glm::vec4(1.0f), builder.addTexture(fenceImage, true, true)};
    bars.alphaMode = AlphaMode::Mask;
    bars.doubleSided = true;
    MaterialDesc hidden{"hidden", glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)};
    const glm::quat flat = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
    addMesh(builder, "floor", quad(6.0f, 6.0f, glm::vec2(3.0f)), builder.addMaterial(floor), glm::vec3(0),
            flat);
    addMesh(builder, "sphere", sphere(0.6f, 24, 12), builder.addMaterial(metal),
            glm::vec3(0.4f, 0.6f, -0.5f));
    addMesh(builder, "fence", quad(1.2f, 0.8f), builder.addMaterial(bars), glm::vec3(-0.9f, 0.4f, 0.4f),
            glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0))); // seen from its back: double-sided
    addMesh(builder, "culled", quad(1.0f, 1.0f), builder.addMaterial(hidden), glm::vec3(0.9f, 0.5f, 1.0f),
            glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0))); // faces away: back-face culled
    NodeDesc camera;
    camera.name = "camera";
    camera.camera = builder.addCamera(0.9f, 0.1f, 50.0f);
    camera.translation = glm::vec3(0.0f, 1.6f, 3.6f);
    camera.rotation = glm::angleAxis(-0.38f, glm::vec3(1, 0, 0));
    builder.addRoot(builder.addNode(camera));
    return builder;
}

// The test scene written to FOLDER/captured.glb and captured 3 x 3 at 48 x 48 (supersampled 2 x 2) from its
// camera into FOLDER/capture.
inline scene::CaptureReport captureTestScene(gpu::Context& context, const std::filesystem::path& folder) {
    using namespace scene;
    testScene().write(folder / "captured.glb", GltfLayout::Binary);
    const Scene captured = loadGltf(folder / "captured.glb");
    CaptureSettings capture;
    capture.columns = capture.rows = 3;
    capture.width = capture.height = 48;
    capture.supersample = 2;
    capture.overlapFraction = 0.95;
    capture.reference =
        cameraOfNode(captured, captured.firstCameraNode(), worldTransformsAt(captured, -1, 0.0f));
    return captureLightField(context, captured, capture, folder / "capture");
}

} // namespace lf::test
