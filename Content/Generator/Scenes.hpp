#pragma once
// The two scenes the project authors (issue 6): written by code at build time.
#include "Scene/GltfBuilder.hpp"
#include "Scene/MeshShapes.hpp"

#include <filesystem>
#include <string>

namespace lf::content {

// (a) "depth_study": a street-like view with a large depth range (about 2.4 m to 30 m), fine printed detail
// near the camera, a chrome sphere and a gold cube (reflective metallic-roughness materials), and a camera
// node "capture_camera" the build captures from.
scene::GltfBuilder depthStudyScene();

// (a') "still_life": a small table top 0.9-1.7 m from its camera "capture_camera", for the gallery's
// display box: a copper ball, a glazed vase, a printed book, a tiled backdrop.
scene::GltfBuilder stillLifeScene();
inline constexpr float kStillLifePitch = -0.42f; // its capture camera's pitch about +X, radians

// The world matrix of each scene's capture camera: the frame of the light field captured from it
// (capture.json's asset_to_world), which LF_light_field.source names so the evaluation can rasterise the
// scene in place.
glm::mat4 depthStudyCaptureCamera();
glm::mat4 stillLifeCaptureCamera();

// What a placement shows and where it came from (paths relative to the file that places it).
struct PlacedAsset {
    std::string asset;   // the light field: a cooked .lfa or a folder
    std::string scene;   // the captured glTF scene
    std::string capture; // the capture's folder (capture.json, depth maps)
    glm::mat4 captureCamera{1.0f};
    glm::vec2 size{1}; // the captured grid's extent, asset metres
};

// The LF_light_field extension of a placement of `placed` (window, or box of `depth` metres).
nlohmann::json lightFieldExtension(const PlacedAsset& placed, bool box, float depth = 0.0f);

// Where the captured light fields sit in the gallery and how big their proxies are.
struct GalleryAssets {
    PlacedAsset window;
    float windowScale = 1.0f; // node scale: world metres per asset metre
    PlacedAsset box;
    float boxDepth = 1.0f;
    float boxScale = 1.0f;
    float boxPitch = 0.0f; // radians: the box asset's capture camera pitch
};

// (b) "gallery": a room with a window in its back wall and a display box on a pedestal, both LF_light_field
// placements, and an animated camera "walk" past the window and around the box.
scene::GltfBuilder galleryScene(const GalleryAssets& assets);

// (c) the evaluation scenes: nothing but one placement of `placed` at the origin (a window, or a box of
// `depth` metres), so camera paths generated along it see it from anywhere (lightfield-scene-eval), with the
// placement's renderer `options` (docs/gltf-extension.md) when not empty.
scene::GltfBuilder placementScene(const PlacedAsset& placed, bool box, float depth = 0.0f,
                                  const nlohmann::json& options = nlohmann::json::object());

// A metallic-roughness material (metallic 0) textured with `image`, tinted by `tint`.
int texturedMaterial(scene::GltfBuilder& builder, const std::string& name, ImageRGBA8 image, float roughness,
                     glm::vec4 tint = glm::vec4(1.0f));

// Places `mesh` with `material` as a root node.
int placeMesh(scene::GltfBuilder& builder, const std::string& name, const scene::MeshData& mesh, int material,
              glm::vec3 translation, glm::quat rotation = glm::quat(1, 0, 0, 0));

} // namespace lf::content
