#include "Scene/SceneAnimation.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <functional>

namespace lf::scene {

float Animation::duration() const {
    float end = 0.0f;
    for (const AnimationChannel& channel : channels)
        if (!channel.times.empty())
            end = std::max(end, channel.times.back());
    return end;
}

int Scene::firstCameraNode() const {
    std::function<int(int)> search = [&](int node) {
        if (nodes[std::size_t(node)].camera >= 0)
            return node;
        for (int child : nodes[std::size_t(node)].children)
            if (int found = search(child); found >= 0)
                return found;
        return -1;
    };
    for (int root : rootNodes)
        if (int found = search(root); found >= 0)
            return found;
    return -1;
}

namespace {

glm::quat toQuat(const glm::vec4& v) {
    return glm::quat(v.w, v.x, v.y, v.z);
}

glm::mat4 composeTrs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

} // namespace

glm::vec4 sampleChannel(const AnimationChannel& channel, float time) {
    const std::vector<float>& times = channel.times;
    const bool rotation = channel.path == AnimatedPath::Rotation;
    auto finish = [&](glm::vec4 v) {
        if (rotation) {
            const glm::quat q = glm::normalize(toQuat(v));
            return glm::vec4(q.x, q.y, q.z, q.w);
        }
        return v;
    };
    if (times.empty())
        return rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
    if (time <= times.front())
        return finish(channel.values.front());
    if (time >= times.back())
        return finish(channel.values.back());
    const auto upper = std::upper_bound(times.begin(), times.end(), time);
    const std::size_t i = std::size_t(upper - times.begin()) - 1;
    if (channel.interpolation == Interpolation::Step)
        return finish(channel.values[i]);
    const float span = times[i + 1] - times[i];
    const float t = span > 0.0f ? (time - times[i]) / span : 0.0f;
    if (rotation) {
        const glm::quat q = glm::slerp(toQuat(channel.values[i]), toQuat(channel.values[i + 1]), t);
        return finish(glm::vec4(q.x, q.y, q.z, q.w));
    }
    return glm::mix(channel.values[i], channel.values[i + 1], t);
}

std::vector<glm::mat4> localTransforms(const Scene& scene, int animation, float time) {
    struct Trs {
        glm::vec3 t;
        glm::quat r;
        glm::vec3 s;
    };
    std::vector<Trs> trs;
    trs.reserve(scene.nodes.size());
    for (const Node& node : scene.nodes)
        trs.push_back({node.translation, node.rotation, node.scale});
    std::vector<bool> animated(scene.nodes.size(), false);
    if (animation >= 0 && std::size_t(animation) < scene.animations.size()) {
        for (const AnimationChannel& channel : scene.animations[std::size_t(animation)].channels) {
            const glm::vec4 v = sampleChannel(channel, time);
            Trs& target = trs[std::size_t(channel.node)];
            animated[std::size_t(channel.node)] = true;
            switch (channel.path) {
            case AnimatedPath::Translation:
                target.t = glm::vec3(v);
                break;
            case AnimatedPath::Rotation:
                target.r = toQuat(v);
                break;
            case AnimatedPath::Scale:
                target.s = glm::vec3(v);
                break;
            }
        }
    }
    std::vector<glm::mat4> local(scene.nodes.size());
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& node = scene.nodes[i];
        // A node with a matrix cannot be animated (glTF 2.0 §5.25), so the matrix wins unless a channel
        // targets the node (the loader rejects that combination).
        local[i] = node.matrix && !animated[i] ? *node.matrix : composeTrs(trs[i].t, trs[i].r, trs[i].s);
    }
    return local;
}

std::vector<glm::mat4> worldTransforms(const Scene& scene, const std::vector<glm::mat4>& local) {
    std::vector<glm::mat4> world(scene.nodes.size(), glm::mat4(1.0f));
    std::vector<bool> done(scene.nodes.size(), false);
    std::function<void(std::size_t)> resolve = [&](std::size_t i) {
        if (done[i])
            return;
        const int parent = scene.nodes[i].parent;
        if (parent >= 0) {
            resolve(std::size_t(parent));
            world[i] = world[std::size_t(parent)] * local[i];
        } else {
            world[i] = local[i];
        }
        done[i] = true;
    };
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
        resolve(i);
    return world;
}

std::vector<glm::mat4> worldTransformsAt(const Scene& scene, int animation, float time) {
    return worldTransforms(scene, localTransforms(scene, animation, time));
}

} // namespace lf::scene
