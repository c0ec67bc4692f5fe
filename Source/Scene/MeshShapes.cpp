#include "Scene/MeshShapes.hpp"

#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>

namespace lf::scene {
namespace {

// One face from its centre, the direction of u and v (right, up as seen from the front) and half sizes.
void addFace(MeshData& mesh, glm::vec3 centre, glm::vec3 right, glm::vec3 up, glm::vec2 half,
             glm::vec2 uvScale) {
    const glm::vec3 normal = glm::normalize(glm::cross(right, up));
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    const std::array<glm::vec2, 4> corners{glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1),
                                           glm::vec2(-1, 1)};
    for (const glm::vec2& c : corners) {
        Vertex v;
        v.position = centre + right * (c.x * half.x) + up * (c.y * half.y);
        v.normal = normal;
        v.uv = glm::vec2((c.x + 1.0f) * 0.5f, (1.0f - c.y) * 0.5f) * uvScale;
        mesh.vertices.push_back(v);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

MeshData cuboid(glm::vec3 size, glm::vec2 uvScale, float facing) {
    MeshData mesh;
    const glm::vec3 h = size * 0.5f;
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    // facing = 1: outward faces; -1: inward (right flipped so the winding reverses).
    addFace(mesh, z * h.z, x * facing, y, {h.x, h.y}, uvScale);
    addFace(mesh, -z * h.z, -x * facing, y, {h.x, h.y}, uvScale);
    addFace(mesh, x * h.x, -z * facing, y, {h.z, h.y}, uvScale);
    addFace(mesh, -x * h.x, z * facing, y, {h.z, h.y}, uvScale);
    addFace(mesh, y * h.y, x * facing, -z, {h.x, h.z}, uvScale);
    addFace(mesh, -y * h.y, x * facing, z, {h.x, h.z}, uvScale);
    return mesh;
}

} // namespace

MeshData quad(float width, float height, glm::vec2 uvScale) {
    MeshData mesh;
    addFace(mesh, glm::vec3(0.0f), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), {width * 0.5f, height * 0.5f},
            uvScale);
    return mesh;
}

MeshData box(glm::vec3 size, glm::vec2 uvScale) {
    return cuboid(size, uvScale, 1.0f);
}

MeshData room(glm::vec3 size, glm::vec2 uvScale) {
    return cuboid(size, uvScale, -1.0f);
}

MeshData sphere(float radius, int segments, int rings) {
    MeshData mesh;
    const float pi = glm::pi<float>();
    for (int r = 0; r <= rings; ++r) {
        const float theta = pi * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * pi * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              -std::sin(theta) * std::sin(phi));
            mesh.vertices.push_back(
                {n * radius, n, glm::vec2(float(s) / float(segments), float(r) / float(rings))});
        }
    }
    const std::uint32_t stride = std::uint32_t(segments + 1);
    for (std::uint32_t r = 0; r < std::uint32_t(rings); ++r)
        for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
            const std::uint32_t a = r * stride + s, b = a + stride;
            mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    return mesh;
}

} // namespace lf::scene
