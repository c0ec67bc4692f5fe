#include "Scene/PlacedSource.hpp"

#include "Core/Error.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lf::scene {

std::vector<ClipPlane> proxyPlanes(const ProxyVolume& volume) {
    std::vector<ClipPlane> planes{{0.0f, 0.0f, -1.0f, 0.0f}}; // behind the camera plane: z <= 0
    if (volume.box) {
        planes.push_back({0.0f, 0.0f, 1.0f, volume.depth});
        planes.push_back({-1.0f, 0.0f, 0.0f, volume.halfExtent.x});
        planes.push_back({1.0f, 0.0f, 0.0f, volume.halfExtent.x});
        planes.push_back({0.0f, -1.0f, 0.0f, volume.halfExtent.y});
        planes.push_back({0.0f, 1.0f, 0.0f, volume.halfExtent.y});
    }
    return planes;
}

float similarityScale(const glm::mat4& m, const std::string& what) {
    const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
    const float s = glm::length(x);
    constexpr float kTolerance = 1e-3f;
    const bool similar =
        s > 0.0f && std::abs(glm::length(y) - s) < kTolerance * s &&
        std::abs(glm::length(z) - s) < kTolerance * s && std::abs(glm::dot(x, y)) < kTolerance * s * s &&
        std::abs(glm::dot(y, z)) < kTolerance * s * s && std::abs(glm::dot(x, z)) < kTolerance * s * s &&
        glm::determinant(glm::mat3(m)) > 0.0f &&
        std::abs(m[0][3]) + std::abs(m[1][3]) + std::abs(m[2][3]) + std::abs(m[3][3] - 1.0f) < kTolerance;
    if (!similar)
        fail(Errc::BadAsset, what,
             ": not a similarity transform (rotation, translation and one uniform scale), so its "
             "captured scene cannot be drawn in place");
    return s;
}

PlacedSource::PlacedSource(gpu::Context& context, const CapturedSource& source, const ProxyVolume& volume,
                           int animation, float time)
    : assetToScene_(source.assetToScene) {
    const Scene scene = loadGltf(source.scene);
    if (animation >= int(scene.animations.size()))
        fail(Errc::BadAsset, source.scene.string(), ": animation ", animation,
             " of the capture does not exist (the scene has ", scene.animations.size(), ")");
    std::vector<ClipPlane> planes;
    for (const ClipPlane& plane : proxyPlanes(volume))
        planes.push_back(transformPlane(plane, assetToScene_));
    clipped_ = clipScene(scene, worldTransformsAt(scene, animation, time), planes);
    identity_.assign(clipped_.nodes.size(), glm::mat4(1.0f));
    rasteriser_ = std::make_unique<SceneRasteriser>(context, clipped_);
}

PlacedSource::~PlacedSource() = default;

SourceFrame PlacedSource::render(const Camera& hostCamera, const glm::mat4& assetToHost, std::uint32_t width,
                                 std::uint32_t height) {
    // Source world -> host world is a similarity of scale s; the host camera seen from the source's world is
    // rigid once that scale is taken out, and its near and far planes shrink by it.
    const glm::mat4 sceneToHost = assetToHost * glm::inverse(assetToScene_);
    const float s = similarityScale(sceneToHost, "the placement's transform");
    Camera camera = hostCamera;
    camera.cameraToWorld =
        glm::inverse(sceneToHost) * hostCamera.cameraToWorld * glm::scale(glm::mat4(1.0f), glm::vec3(s));
    camera.znear = hostCamera.znear / s;
    camera.zfar = hostCamera.zfar / s;
    if (!target_ || target_->width() != width || target_->height() != height)
        target_ = rasteriser_->createTarget(width, height);
    RenderedFrame rendered = rasteriser_->render(*target_, camera, identity_, Lighting{}, true);

    SourceFrame frame;
    frame.colour = std::move(rendered.colour);
    const std::size_t pixels = std::size_t(width) * height;
    frame.assetPoints.resize(pixels);
    frame.hostDepth.resize(pixels);
    const glm::mat4 sceneToAsset = glm::inverse(assetToScene_);
    for (std::size_t i = 0; i < pixels; ++i) {
        const float* p = rendered.position.data.data() + 4 * i;
        frame.hostDepth[i] = p[3] > 0.0f ? p[3] * s : 0.0f;
        frame.assetPoints[i] = glm::vec3(sceneToAsset * glm::vec4(p[0], p[1], p[2], 1.0f));
    }
    return frame;
}

} // namespace lf::scene
