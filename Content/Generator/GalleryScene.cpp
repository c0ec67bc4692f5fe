#include "Scene/LightFieldExtension.hpp"
#include "Scenes.hpp"
#include "Textures.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace lf::content {

using namespace scene;

namespace {

constexpr float kRoomWidth = 8.0f;  // x in [-4, 4]
constexpr float kRoomHeight = 3.0f; // y in [0, 3]
constexpr float kRoomDepth = 10.0f; // z in [-10, 0]
const glm::vec3 kWindowCentre(-1.5f, 1.55f, -kRoomDepth);
const glm::vec3 kPedestal(1.6f, 0.25f, -5.9f); // a low, long plinth under the display box
const glm::vec3 kBoxFace(1.6f, 1.45f, -5.2f);  // centre of the box's window

glm::quat facing(glm::vec3 normal) {
    // quad() faces +Z; rotate it to face `normal` (a unit axis).
    if (normal.z < -0.5f)
        return glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0));
    if (normal.x > 0.5f)
        return glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 1, 0));
    if (normal.x < -0.5f)
        return glm::angleAxis(-glm::half_pi<float>(), glm::vec3(0, 1, 0));
    if (normal.y > 0.5f)
        return glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
    if (normal.y < -0.5f)
        return glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0));
    return glm::quat(1, 0, 0, 0);
}

// The rotation of a camera at `eye` looking at `target`, +Y up.
glm::vec4 lookRotation(glm::vec3 eye, glm::vec3 target) {
    const glm::quat q = glm::quat_cast(glm::inverse(glm::lookAtRH(eye, target, glm::vec3(0, 1, 0))));
    return {q.x, q.y, q.z, q.w};
}

void addWalkCamera(GltfBuilder& b, glm::vec3 windowCentre, glm::vec3 boxFace) {
    NodeDesc camera;
    camera.name = "walk_camera";
    camera.camera = b.addCamera(0.9f, 0.05f, 200.0f);
    camera.translation = glm::vec3(-2.6f, 1.6f, -2.5f);
    const int node = b.addNode(camera);
    b.addRoot(node);
    // Past the window (looking at it), then around the display box (looking at it).
    struct Key {
        float time;
        glm::vec3 eye;
        glm::vec3 target;
    };
    std::vector<Key> keys{{0.0f, {-2.8f, 1.6f, -3.0f}, windowCentre},
                          {1.0f, {-1.6f, 1.6f, -4.6f}, windowCentre},
                          {2.0f, {-0.2f, 1.6f, -5.2f}, windowCentre + glm::vec3(0.6f, 0.0f, 0.0f)}};
    // Around the display box, within the angles its light field saw: the still life's camera looked down
    // by the box's pitch, so the orbit looks down at the box's window along its normal, +-25 degrees.
    for (int i = 0; i <= 4; ++i) {
        const float angle = glm::radians(-25.0f + 12.5f * float(i));
        const glm::vec3 normal(std::sin(angle), std::sin(-kStillLifePitch),
                               std::cos(angle) * std::cos(kStillLifePitch));
        keys.push_back({2.6f + 0.35f * float(i), boxFace + 1.7f * glm::normalize(normal),
                        boxFace + glm::vec3(0, -0.3f, -0.5f)});
    }
    std::vector<float> times;
    std::vector<glm::vec4> positions, rotations;
    glm::vec4 previous(0.0f);
    for (const Key& key : keys) {
        times.push_back(key.time);
        positions.push_back(glm::vec4(key.eye, 0.0f));
        glm::vec4 rotation = lookRotation(key.eye, key.target);
        if (glm::dot(rotation, previous) < 0.0f)
            rotation = -rotation; // the short way round between keys
        rotations.push_back(rotation);
        previous = rotation;
    }
    b.addAnimation("walk", node, AnimatedPath::Translation, times, positions);
    b.addAnimation("walk", node, AnimatedPath::Rotation, times, rotations);
}

} // namespace

nlohmann::json lightFieldExtension(const PlacedAsset& placed, bool box, float depth) {
    nlohmann::json transform = nlohmann::json::array();
    for (int i = 0; i < 16; ++i)
        transform.push_back(placed.captureCamera[i / 4][i % 4]); // column-major, as glTF node matrices
    nlohmann::json extension = {
        {"asset", placed.asset},
        {"proxy", box ? "box" : "window"},
        {"size", {placed.size.x, placed.size.y}},
        {"focus", "live"},
        {"source", {{"scene", placed.scene}, {"transform", transform}, {"capture", placed.capture}}}};
    if (box)
        extension["depth"] = depth;
    return extension;
}

GltfBuilder placementScene(const PlacedAsset& placed, bool box, float depth, const nlohmann::json& options) {
    GltfBuilder b;
    NodeDesc node;
    node.name = box ? "box_light_field" : "window_light_field";
    nlohmann::json extension = lightFieldExtension(placed, box, depth);
    if (!options.empty())
        extension["options"] = options;
    node.extensions = {{kLightFieldExtension, extension}};
    b.addRoot(b.addNode(node));
    b.useExtension(kLightFieldExtension);
    return b;
}

GltfBuilder galleryScene(const GalleryAssets& assets) {
    GltfBuilder b;
    auto textured = [&](const std::string& name, ImageRGBA8 image, float roughness) {
        return texturedMaterial(b, name, std::move(image), roughness);
    };
    const int floor = textured("floor", plankTexture(512, glm::vec3(0.5f, 0.34f, 0.2f), 21), 0.5f);
    const int plaster = textured(
        "plaster", noiseTexture(256, glm::vec3(0.72f, 0.7f, 0.66f), glm::vec3(0.9f, 0.88f, 0.84f), 4, 23),
        1.0f);
    const int marble =
        textured("marble", noiseTexture(256, glm::vec3(0.6f, 0.6f, 0.62f), glm::vec3(0.95f), 6, 29), 0.25f);
    const int crate = textured("crate", plankTexture(256, glm::vec3(0.62f, 0.5f, 0.32f), 31), 0.8f);
    MaterialDesc frame{"frame", glm::vec4(0.12f, 0.12f, 0.14f, 1.0f), -1, 0.8f, 0.4f};
    const int frameMaterial = b.addMaterial(frame);

    const float w = kRoomWidth, h = kRoomHeight, d = kRoomDepth;
    placeMesh(b, "floor", quad(w, d, glm::vec2(2.0f, 2.5f)), floor, {0, 0, -d / 2}, facing({0, 1, 0}));
    placeMesh(b, "ceiling", quad(w, d, glm::vec2(2.0f, 2.5f)), plaster, {0, h, -d / 2}, facing({0, -1, 0}));
    placeMesh(b, "wall_left", quad(d, h, glm::vec2(2.5f, 0.75f)), plaster, {-w / 2, h / 2, -d / 2},
              facing({1, 0, 0}));
    placeMesh(b, "wall_right", quad(d, h, glm::vec2(2.5f, 0.75f)), plaster, {w / 2, h / 2, -d / 2},
              facing({-1, 0, 0}));
    placeMesh(b, "wall_front", quad(w, h, glm::vec2(2.0f, 0.75f)), plaster, {0, h / 2, 0},
              facing({0, 0, -1}));

    // The back wall with a hole for the window: four quads around it.
    const glm::vec2 window = assets.window.size * assets.windowScale;
    const glm::vec3 c = kWindowCentre;
    const float left = c.x - window.x / 2, right = c.x + window.x / 2;
    const float bottom = c.y - window.y / 2, top = c.y + window.y / 2;
    placeMesh(b, "back_left", quad(left + w / 2, h), plaster, {(left - w / 2) / 2, h / 2, -d},
              facing({0, 0, 1}));
    placeMesh(b, "back_right", quad(w / 2 - right, h), plaster, {(right + w / 2) / 2, h / 2, -d},
              facing({0, 0, 1}));
    placeMesh(b, "back_below", quad(window.x, bottom), plaster, {c.x, bottom / 2, -d}, facing({0, 0, 1}));
    placeMesh(b, "back_above", quad(window.x, h - top), plaster, {c.x, (top + h) / 2, -d}, facing({0, 0, 1}));
    // A frame around the window, proud of the wall.
    const float t = 0.06f;
    placeMesh(b, "frame_top", box({window.x + 2 * t, t, 0.08f}), frameMaterial,
              {c.x, top + t / 2, -d + 0.04f});
    placeMesh(b, "frame_bottom", box({window.x + 2 * t, t, 0.08f}), frameMaterial,
              {c.x, bottom - t / 2, -d + 0.04f});
    placeMesh(b, "frame_left", box({t, window.y, 0.08f}), frameMaterial, {left - t / 2, c.y, -d + 0.04f});
    placeMesh(b, "frame_right", box({t, window.y, 0.08f}), frameMaterial, {right + t / 2, c.y, -d + 0.04f});

    NodeDesc windowNode;
    windowNode.name = "window_light_field";
    windowNode.translation = c;
    windowNode.scale = glm::vec3(assets.windowScale);
    windowNode.extensions = {{kLightFieldExtension, lightFieldExtension(assets.window, false)}};
    b.addRoot(b.addNode(windowNode));

    // The display box on a marble pedestal, its window facing the room.
    placeMesh(b, "pedestal", box({0.8f, 0.5f, 1.6f}), marble, kPedestal);
    // The box is placed as its asset was captured: the still life's camera looked down by
    // assets.boxPitch, so the box is tilted by the same pitch and its table top lies level in the room.
    NodeDesc boxNode;
    boxNode.name = "display_box_light_field";
    boxNode.translation = kBoxFace;
    boxNode.rotation = glm::angleAxis(assets.boxPitch, glm::vec3(1, 0, 0));
    boxNode.scale = glm::vec3(assets.boxScale);
    nlohmann::json boxExtension = lightFieldExtension(assets.box, true, assets.boxDepth);
    boxExtension["options"] = {
        {"edge_fade", 0.5}}; // rays entering through the box's sides meet the plane outside the grid
    boxNode.extensions = {{kLightFieldExtension, boxExtension}};
    b.addRoot(b.addNode(boxNode));
    // A crate in front of the window: the light field must composite behind it by depth.
    placeMesh(b, "crate", box(glm::vec3(0.7f)), crate, {c.x + 0.7f, 0.35f, -d + 1.2f},
              glm::angleAxis(0.3f, glm::vec3(0, 1, 0)));

    b.useExtension(kLightFieldExtension);
    addWalkCamera(b, c, kBoxFace);
    return b;
}

} // namespace lf::content
