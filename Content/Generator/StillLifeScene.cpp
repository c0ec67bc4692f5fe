#include "Scenes.hpp"
#include "Textures.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace lf::content {

using namespace scene;

glm::mat4 stillLifeCaptureCamera() {
    return glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.6f, 0.0f)) *
           glm::mat4_cast(glm::angleAxis(kStillLifePitch, glm::vec3(1, 0, 0)));
}

GltfBuilder stillLifeScene() {
    GltfBuilder b;
    auto textured = [&](const std::string& name, ImageRGBA8 image, float roughness) {
        return texturedMaterial(b, name, std::move(image), roughness);
    };
    const int cloth = textured(
        "cloth", noiseTexture(256, glm::vec3(0.25f, 0.12f, 0.1f), glm::vec3(0.55f, 0.25f, 0.2f), 4, 41),
        1.0f);
    const int backdrop = textured(
        "backdrop", tileTexture(256, 6, glm::vec3(0.3f, 0.4f, 0.5f), glm::vec3(0.7f, 0.75f, 0.8f)), 0.9f);
    const int print = textured("label", printTexture(256, 43), 0.7f);
    MaterialDesc copper{"copper", glm::vec4(0.95f, 0.6f, 0.45f, 1.0f), -1, 1.0f, 0.25f};
    MaterialDesc glaze{"glaze", glm::vec4(0.2f, 0.45f, 0.3f, 1.0f), -1, 0.0f, 0.2f};
    const int copperMaterial = b.addMaterial(copper);
    const int glazeMaterial = b.addMaterial(glaze);

    // A small table top seen from 0.6 m above it, 1.2 m away: everything between 0.9 and 1.7 m deep.
    const glm::quat flat = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
    placeMesh(b, "table", quad(1.8f, 1.25f, glm::vec2(2.5f, 1.7f)), cloth, glm::vec3(0.0f, 0.0f, -1.1f),
              flat);
    placeMesh(b, "backdrop", quad(1.8f, 1.0f, glm::vec2(2.25f, 1.25f)), backdrop,
              glm::vec3(0.0f, 0.5f, -1.7f));
    placeMesh(b, "copper_ball", sphere(0.11f, 40, 20), copperMaterial, glm::vec3(-0.18f, 0.11f, -1.15f));
    placeMesh(b, "vase", sphere(0.09f, 32, 16), glazeMaterial, glm::vec3(0.2f, 0.09f, -1.4f));
    placeMesh(b, "book", box(glm::vec3(0.22f, 0.05f, 0.3f)), print, glm::vec3(0.05f, 0.025f, -1.0f),
              glm::angleAxis(0.4f, glm::vec3(0, 1, 0)));

    NodeDesc camera;
    camera.name = "capture_camera";
    camera.camera = b.addCamera(0.7f, 0.05f, 20.0f);
    const glm::mat4 pose = stillLifeCaptureCamera();
    camera.translation = glm::vec3(pose[3]);
    camera.rotation = glm::quat_cast(glm::mat3(pose));
    b.addRoot(b.addNode(camera));
    return b;
}

} // namespace lf::content
