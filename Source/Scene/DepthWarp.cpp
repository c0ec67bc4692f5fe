#include "Scene/DepthWarp.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lf::scene {

void validate(const DepthWarp& warp) {
    if (!(warp.factor > 0.0 && warp.factor <= 1.0))
        fail(Errc::InvalidArgument, "depth warp factor ", warp.factor,
             " is not in (0, 1] (1 keeps the depth, 0.5 halves its range)");
    if (!(warp.focus > 0.0) || !std::isfinite(warp.focus))
        fail(Errc::InvalidArgument, "depth warp focus distance ", warp.focus, " m must be positive");
}

glm::vec3 warpCameraPoint(const glm::vec3& point, const DepthWarp& warp) {
    const double depth = -double(point.z);
    if (!(depth > 0.0))
        return point;
    const double warped = warp.factor * (depth - warp.focus) + warp.focus; // > 0 for k in (0, 1]
    const double scale = warped / depth;
    return {float(point.x * scale), float(point.y * scale), float(-warped)};
}

std::vector<glm::mat4> identityWorld(const Scene& scene) {
    return std::vector<glm::mat4>(scene.nodes.size(), glm::mat4(1.0f));
}

namespace {

// Subdivisions per edge so that no sub-edge is longer than this fraction of the nearest vertex's depth: the
// warp is not affine, so only vertices land exactly; small triangles keep the surfaces between them close.
constexpr double kEdgeOverDepth = 0.02;
constexpr int kMaxSubdivisions = 64;

struct Corner {
    Vertex vertex;     // object space
    glm::vec3 world{}; // its world position
};

Vertex lerp(const Vertex& a, const Vertex& b, const Vertex& c, float u, float v) {
    const float w = 1.0f - u - v;
    Vertex out;
    out.position = w * a.position + u * b.position + v * c.position;
    out.normal = w * a.normal + u * b.normal + v * c.normal;
    out.uv = w * a.uv + u * b.uv + v * c.uv;
    return out;
}

} // namespace

Scene warpSceneDepth(const Scene& scene, const std::vector<glm::mat4>& world, const Camera& camera,
                     const DepthWarp& warp) {
    validate(warp);
    if (world.size() != scene.nodes.size())
        fail(Errc::InvalidArgument, "depth warp: ", world.size(), " node matrices for ", scene.nodes.size(),
             " nodes");
    Scene result = scene;
    result.animations.clear();
    result.meshes.clear();
    result.vertices.clear();
    result.indices.clear();
    const glm::mat4 worldToCamera = glm::inverse(camera.cameraToWorld);
    auto depthOf = [&](const glm::vec3& p) {
        return -double((worldToCamera * glm::vec4(p, 1.0f)).z);
    };
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        Node& node = result.nodes[n];
        node.matrix = glm::mat4(1.0f);
        if (node.mesh < 0)
            continue;
        const glm::mat4& model = world[n];
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
        auto emit = [&](const Vertex& objectVertex) {
            Vertex vertex = objectVertex;
            const glm::vec3 inCamera = glm::vec3(worldToCamera * model * glm::vec4(vertex.position, 1.0f));
            vertex.position =
                glm::vec3(camera.cameraToWorld * glm::vec4(warpCameraPoint(inCamera, warp), 1.0f));
            vertex.normal = glm::normalize(normalMatrix * vertex.normal);
            result.vertices.push_back(vertex);
        };
        Mesh mesh = scene.meshes[std::size_t(node.mesh)];
        for (Primitive& primitive : mesh.primitives) {
            const std::uint32_t firstIndex = std::uint32_t(result.indices.size());
            const std::int32_t base = std::int32_t(result.vertices.size());
            for (std::uint32_t t = 0; t + 2 < primitive.indexCount; t += 3) {
                Corner corners[3];
                double nearest = 1e30, longest = 0.0;
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t index = scene.indices[primitive.firstIndex + t + std::uint32_t(k)];
                    corners[k].vertex = scene.vertices[std::size_t(primitive.vertexOffset) + index];
                    corners[k].world = glm::vec3(model * glm::vec4(corners[k].vertex.position, 1.0f));
                    nearest = std::min(nearest, depthOf(corners[k].world));
                }
                for (int k = 0; k < 3; ++k)
                    longest =
                        std::max(longest, double(glm::length(corners[k].world - corners[(k + 1) % 3].world)));
                const int parts = std::clamp(
                    int(std::ceil(longest / (kEdgeOverDepth * std::max(nearest, 0.05 * warp.focus)))), 1,
                    kMaxSubdivisions);
                // Vertices of the sub-triangles, row by row of the barycentric lattice.
                const std::uint32_t first = std::uint32_t(result.vertices.size()) - std::uint32_t(base);
                for (int i = 0; i <= parts; ++i)
                    for (int j = 0; j <= parts - i; ++j)
                        emit(lerp(corners[0].vertex, corners[1].vertex, corners[2].vertex,
                                  float(i) / float(parts), float(j) / float(parts)));
                auto at = [&](int i, int j) { // lattice vertex (i, j), rows of parts + 1 − i vertices
                    return first + std::uint32_t(i * (parts + 1) - i * (i - 1) / 2 + j);
                };
                for (int i = 0; i < parts; ++i)
                    for (int j = 0; j < parts - i; ++j) {
                        result.indices.insert(result.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
                        if (j + 1 < parts - i)
                            result.indices.insert(result.indices.end(),
                                                  {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
                    }
            }
            primitive.firstIndex = firstIndex;
            primitive.indexCount = std::uint32_t(result.indices.size()) - firstIndex;
            primitive.vertexOffset = base;
        }
        node.mesh = int(result.meshes.size());
        result.meshes.push_back(std::move(mesh));
    }
    return result;
}

} // namespace lf::scene
