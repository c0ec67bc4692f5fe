#include "Scenes.hpp"
#include "Textures.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace lf::content {

using namespace scene;

int placeMesh(GltfBuilder& builder, const std::string& name, const MeshData& mesh, int material,
              glm::vec3 translation, glm::quat rotation) {
    NodeDesc node;
    node.name = name;
    node.mesh = builder.addMesh(name, mesh.vertices, mesh.indices, material);
    node.translation = translation;
    node.rotation = rotation;
    const int index = builder.addNode(node);
    builder.addRoot(index);
    return index;
}

int texturedMaterial(GltfBuilder& builder, const std::string& name, ImageRGBA8 image, float roughness,
                     glm::vec4 tint) {
    MaterialDesc material;
    material.name = name;
    material.baseColor = tint;
    material.baseColorTexture = builder.addTexture(builder.addImage(std::move(image), name));
    material.roughness = roughness;
    return builder.addMaterial(material);
}

glm::mat4 depthStudyCaptureCamera() {
    return glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.2f, 0.0f));
}

GltfBuilder depthStudyScene() {
    GltfBuilder b;
    auto textured = [&](const std::string& name, ImageRGBA8 image, float roughness = 0.9f) {
        return texturedMaterial(b, name, std::move(image), roughness);
    };
    const int ground = textured("ground", plankTexture(512, glm::vec3(0.55f, 0.4f, 0.28f), 3));
    const int bricks =
        textured("bricks", brickTexture(512, glm::vec3(0.62f, 0.3f, 0.22f), glm::vec3(0.75f), 5));
    const int print = textured("print", printTexture(512, 11), 0.7f);
    const int stone = textured(
        "stone", noiseTexture(256, glm::vec3(0.35f, 0.37f, 0.4f), glm::vec3(0.8f, 0.78f, 0.72f), 4, 17));
    const int tiles = textured(
        "tiles", tileTexture(256, 8, glm::vec3(0.15f, 0.35f, 0.55f), glm::vec3(0.9f, 0.85f, 0.7f)), 0.6f);
    MaterialDesc chrome{"chrome", glm::vec4(0.92f, 0.92f, 0.95f, 1.0f), -1, 1.0f, 0.15f};
    MaterialDesc gold{"gold", glm::vec4(1.0f, 0.78f, 0.34f, 1.0f), -1, 1.0f, 0.3f};
    const int chromeMaterial = b.addMaterial(chrome);
    const int goldMaterial = b.addMaterial(gold);

    const glm::quat flat = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
    placeMesh(b, "ground", quad(16.0f, 40.0f, glm::vec2(4.0f, 10.0f)), ground, glm::vec3(0.0f, 0.0f, -18.0f),
              flat);
    placeMesh(b, "back_wall", quad(32.0f, 14.0f, glm::vec2(3.0f, 1.3f)), bricks,
              glm::vec3(0.0f, 7.0f, -30.0f));
    placeMesh(b, "page", box(glm::vec3(0.5f, 0.36f, 0.02f)), print, glm::vec3(-0.42f, 1.12f, -2.5f),
              glm::angleAxis(0.35f, glm::vec3(0, 1, 0)));
    placeMesh(b, "sphere", sphere(0.24f, 48, 24), chromeMaterial, glm::vec3(0.32f, 0.98f, -3.0f));
    placeMesh(b, "stand", box(glm::vec3(0.3f, 0.74f, 0.3f)), tiles, glm::vec3(0.32f, 0.37f, -3.0f));
    placeMesh(b, "gold_cube", box(glm::vec3(0.7f)), goldMaterial, glm::vec3(-1.1f, 0.35f, -5.5f),
              glm::angleAxis(0.5f, glm::vec3(0, 1, 0)));
    const float pillars[][2] = {
        {1.6f, -6.5f}, {-2.2f, -9.5f}, {2.6f, -13.0f}, {-3.0f, -18.0f}, {3.8f, -23.0f}};
    int index = 0;
    for (const auto& p : pillars)
        placeMesh(b, "pillar_" + std::to_string(index++),
                  box(glm::vec3(0.5f, 4.0f, 0.5f), glm::vec2(1.0f, 4.0f)), stone,
                  glm::vec3(p[0], 2.0f, p[1]));

    NodeDesc camera;
    camera.name = "capture_camera";
    camera.camera = b.addCamera(0.7f, 0.1f, 100.0f);
    camera.translation = glm::vec3(depthStudyCaptureCamera()[3]);
    b.addRoot(b.addNode(camera));
    return b;
}

} // namespace lf::content
