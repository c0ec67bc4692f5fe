#pragma once
// Evaluating a scene at a time: animated node transforms (glTF LINEAR and STEP samplers for translation,
// rotation and scale) and the world matrices of the node hierarchy.
#include "Scene/SceneModel.hpp"

#include <vector>

namespace lf::scene {

// Local transforms of every node at `time` seconds under `animation` (-1: the rest pose). Times before the
// first key hold the first value, after the last key the last one.
std::vector<glm::mat4> localTransforms(const Scene& scene, int animation, float time);

// World matrices of every node from its local matrices (parents first, whatever the node order).
std::vector<glm::mat4> worldTransforms(const Scene& scene, const std::vector<glm::mat4>& local);

// Both of the above in one call.
std::vector<glm::mat4> worldTransformsAt(const Scene& scene, int animation, float time);

// The value of one channel at `time` (xyz or a normalised quaternion in xyzw).
glm::vec4 sampleChannel(const AnimationChannel& channel, float time);

} // namespace lf::scene
