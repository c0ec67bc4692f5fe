#include "Scene/SceneClipping.hpp"

#include <functional>

namespace lf::scene {
namespace {

float side(const ClipPlane& plane, const Vertex& v) {
    return glm::dot(glm::vec3(plane), v.position) + plane.w;
}

Vertex lerp(const Vertex& a, const Vertex& b, float t) {
    Vertex v;
    v.position = glm::mix(a.position, b.position, t);
    v.normal = glm::mix(a.normal, b.normal, t);
    v.uv = glm::mix(a.uv, b.uv, t);
    return v;
}

// One polygon clipped by one plane (Sutherland-Hodgman); empty when it lies wholly outside.
std::vector<Vertex> clipPolygon(const std::vector<Vertex>& polygon, const ClipPlane& plane) {
    std::vector<Vertex> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vertex& a = polygon[i];
        const Vertex& b = polygon[(i + 1) % polygon.size()];
        const float sa = side(plane, a), sb = side(plane, b);
        if (sa >= 0.0f)
            out.push_back(a);
        if ((sa >= 0.0f) != (sb >= 0.0f))
            out.push_back(lerp(a, b, sa / (sa - sb)));
    }
    return out;
}

} // namespace

ClipPlane transformPlane(const ClipPlane& plane, const glm::mat4& frameToWorld) {
    const glm::vec3 normal = glm::mat3(frameToWorld) * glm::vec3(plane);
    const glm::vec3 origin = glm::vec3(frameToWorld * glm::vec4(-plane.w * glm::vec3(plane), 1.0f)) /
                             glm::dot(glm::vec3(plane), glm::vec3(plane));
    return {normal, -glm::dot(normal, origin)};
}

Scene clipScene(const Scene& scene, const std::vector<glm::mat4>& world, std::span<const ClipPlane> planes) {
    Scene clipped;
    clipped.source = scene.source;
    clipped.materials = scene.materials;
    clipped.textures = scene.textures;
    clipped.images = scene.images;
    std::function<void(int)> visit = [&](int index) {
        const Node& node = scene.nodes[std::size_t(index)];
        if (node.mesh >= 0) {
            const glm::mat4& model = world[std::size_t(index)];
            const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
            Mesh mesh;
            mesh.name = scene.meshes[std::size_t(node.mesh)].name;
            for (const Primitive& primitive : scene.meshes[std::size_t(node.mesh)].primitives) {
                Primitive out;
                out.material = primitive.material;
                out.vertexOffset = std::int32_t(clipped.vertices.size());
                out.firstIndex = std::uint32_t(clipped.indices.size());
                std::uint32_t emitted = 0;
                for (std::uint32_t i = 0; i + 2 < primitive.indexCount; i += 3) {
                    std::vector<Vertex> polygon;
                    for (std::uint32_t k = 0; k < 3; ++k) {
                        Vertex v = scene.vertices[std::size_t(
                            primitive.vertexOffset +
                            std::int32_t(scene.indices[primitive.firstIndex + i + k]))];
                        v.position = glm::vec3(model * glm::vec4(v.position, 1.0f));
                        v.normal = normalMatrix * v.normal;
                        polygon.push_back(v);
                    }
                    for (const ClipPlane& plane : planes) {
                        polygon = clipPolygon(polygon, plane);
                        if (polygon.empty())
                            break;
                    }
                    // A triangle fan over the clipped convex polygon, in the triangle's winding (as the
                    // rasteriser draws the node, which does not flip mirrored nodes either).
                    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
                        for (const Vertex* v : {&polygon[0], &polygon[k], &polygon[k + 1]}) {
                            clipped.indices.push_back(emitted++);
                            clipped.vertices.push_back(*v);
                        }
                    }
                }
                out.indexCount = emitted;
                if (emitted > 0)
                    mesh.primitives.push_back(out);
            }
            if (!mesh.primitives.empty()) {
                Node flat;
                flat.name = node.name;
                flat.mesh = int(clipped.meshes.size());
                clipped.meshes.push_back(std::move(mesh));
                clipped.rootNodes.push_back(int(clipped.nodes.size()));
                clipped.nodes.push_back(std::move(flat));
            }
        }
        for (int child : node.children)
            visit(child);
    };
    for (int root : scene.rootNodes)
        visit(root);
    return clipped;
}

} // namespace lf::scene
