#pragma once
// Internal to engine/scene: glTF 2.0 animations ("Animations"), read and checked once, then evaluated into the
// nodes' local transforms at a time t. A channel animates one node's translation, rotation or scale (or its
// mesh's morph weights) through a sampler of keyframes (scene/keyframe_interpolation.h).

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_scene_graph.h"
#include "scene/keyframe_interpolation.h"

namespace dacrt::gltf {

enum class AnimatedProperty { translation, rotation, scale, weights };

struct AnimationChannel {
  size_t node;
  AnimatedProperty property;
  KeyframeTrack track;  ///< checked: times strictly increasing and finite, values finite, counts matching
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;
  double start = 0, end = 0;  ///< the earliest and latest keyframe time over its channels (seconds)
};

/// Every animation of the file, checked. Throws SceneError naming the file, the animation and the channel or
/// sampler for: a channel targeting a node out of range, or one whose transform is a matrix (the specification
/// animates only TRS nodes), an unknown path or interpolation, a sampler out of range, inputs that are not
/// SCALAR FLOAT, keyframe times that are not finite and strictly increasing, output counts that do not match
/// the inputs (three per key for CUBICSPLINE), non-finite values, a zero rotation quaternion.
std::vector<Animation> read_animations(const tinygltf::Model& model, const std::string& source);

/// The animation a user names, among the file's animation `names` in order: a decimal index, or a name. Throws SceneError listing the file's animations.
size_t find_animation(const std::vector<std::string>& names, const std::string& name_or_index,
                      const std::string& source);

/// The local transforms the animation gives its nodes at time t (seconds; held before its start and after its
/// end): T * R * S from the node's own TRS with the animated properties replaced. Nodes the animation does not
/// move are nullopt (their own transform stands). Morph weights are not part of a transform and are left out.
std::vector<std::optional<Mat4d>> animated_local_transforms(const tinygltf::Model& model, const Animation& animation,
                                                            double t);

/// The morph weights the animation gives its nodes at time t (one per target of the node's mesh); nullopt for
/// nodes whose weights it does not animate.
std::vector<std::optional<std::vector<float>>> animated_morph_weights(const tinygltf::Model& model,
                                                                      const Animation& animation, double t);

}  // namespace dacrt::gltf
