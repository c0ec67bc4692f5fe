#include "Scene/Camera.hpp"

#include "Core/Error.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lf::scene {

glm::mat4 Camera::view() const {
    return glm::inverse(cameraToWorld);
}

glm::mat4 Camera::projection(float aspect) const {
    glm::mat4 projection = glm::perspectiveRH_ZO(yfov, aspect, znear, zfar);
    projection[1][1] *= -1.0f; // Vulkan's clip space has y down; the image stays upright
    projection[2][0] -= projection[0][0] * frustumShift;
    return projection;
}

Camera lookAt(const glm::vec3& eye, const glm::vec3& target, float yfov) {
    Camera camera;
    camera.cameraToWorld = glm::inverse(glm::lookAtRH(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)));
    camera.yfov = yfov;
    return camera;
}

int findCameraNode(const Scene& scene, const std::optional<std::string>& name) {
    if (!name) {
        const int node = scene.firstCameraNode();
        if (node < 0)
            fail(Errc::BadAsset, scene.source.string(), ": the scene has no camera node");
        return node;
    }
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].name == *name && scene.nodes[i].camera >= 0)
            return int(i);
    fail(Errc::InvalidArgument, scene.source.string(), ": no node named '", *name, "' carries a camera");
}

Camera cameraOfNode(const Scene& scene, int node, const std::vector<glm::mat4>& world) {
    if (node < 0 || std::size_t(node) >= scene.nodes.size() || scene.nodes[std::size_t(node)].camera < 0)
        fail(Errc::InvalidArgument, "node ", node, " carries no camera");
    const PerspectiveCamera& source = scene.cameras[std::size_t(scene.nodes[std::size_t(node)].camera)];
    const glm::mat4& m = world[std::size_t(node)];
    Camera camera;
    camera.cameraToWorld = glm::mat4(glm::vec4(glm::normalize(glm::vec3(m[0])), 0.0f),
                                     glm::vec4(glm::normalize(glm::vec3(m[1])), 0.0f),
                                     glm::vec4(glm::normalize(glm::vec3(m[2])), 0.0f), m[3]);
    camera.yfov = source.yfov;
    camera.znear = source.znear;
    camera.zfar = source.zfar.value_or(1000.0f);
    return camera;
}

float verticalFov(float horizontal, float width, float height) {
    return 2.0f * std::atan(std::tan(horizontal / 2.0f) * height / width);
}

float horizontalFov(float vertical, float width, float height) {
    return 2.0f * std::atan(std::tan(vertical / 2.0f) * width / height);
}

} // namespace lf::scene
