#include "scene/gltf_animation.h"

#include <cmath>

#include "scene/gltf_accessor_reader.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/triangle_mesh.h"

namespace dacrt::gltf {
namespace {

std::optional<AnimatedProperty> property_named(const std::string& path) {
  if (path == "translation") return AnimatedProperty::translation;
  if (path == "rotation") return AnimatedProperty::rotation;
  if (path == "scale") return AnimatedProperty::scale;
  if (path == "weights") return AnimatedProperty::weights;
  return std::nullopt;
}

std::optional<Interpolation> interpolation_named(const std::string& name) {
  if (name.empty() || name == "LINEAR") return Interpolation::linear;  // the specification's default
  if (name == "STEP") return Interpolation::step;
  if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
  return std::nullopt;
}

/// Morph weights per keyframe: the targets of the node's mesh (the specification: "the number of output
/// elements ... equals the number of morph targets").
size_t morph_target_count(const tinygltf::Model& model, const tinygltf::Node& node) {
  if (node.mesh < 0 || size_t(node.mesh) >= model.meshes.size()) return 0;
  const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
  return mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
}

KeyframeTrack read_track(const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler,
                         AnimatedProperty property, size_t weights, const std::string& what) {
  KeyframeTrack track;
  const std::optional<Interpolation> mode = interpolation_named(sampler.interpolation);
  if (!mode) throw SceneError(what + ": unknown interpolation '" + sampler.interpolation + "'");
  track.mode = *mode;
  track.rotation = property == AnimatedProperty::rotation;
  track.components = property == AnimatedProperty::rotation ? 4 : property == AnimatedProperty::weights ? 1 : 3;
  track.times = read_animation_values(model, sampler.input, what + ", input", 1, false, "keyframe times");
  if (track.times.empty()) throw SceneError(what + ": no keyframes");
  for (size_t k = 0; k < track.times.size(); ++k) {
    if (!std::isfinite(track.times[k])) throw SceneError(what + ": keyframe time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(track.times[k] > track.times[k - 1])) {
      throw SceneError(what + ": keyframe times do not increase: " + std::to_string(track.times[k - 1]) + " then " +
                       std::to_string(track.times[k]) + " (keys " + std::to_string(k - 1) + " and " +
                       std::to_string(k) + ")");
    }
  }
  const bool rotation_or_weights = property == AnimatedProperty::rotation || property == AnimatedProperty::weights;
  track.values = read_animation_values(model, sampler.output, what + ", output", int(track.components),
                                       rotation_or_weights, "animated values");
  // Weights: one scalar element per target per key, read as a track of `weights` components.
  if (property == AnimatedProperty::weights) track.components = std::max<size_t>(1, weights);
  const size_t per_key = (track.mode == Interpolation::cubic_spline ? 3 : 1) * track.components;
  if (track.values.size() != per_key * track.times.size()) {
    throw SceneError(what + ": " + std::to_string(track.values.size() / track.components) + " output values for " +
                     std::to_string(track.times.size()) + " keyframes (" +
                     (track.mode == Interpolation::cubic_spline ? "CUBICSPLINE needs 3 per key" : "1 per key") +
                     (property == AnimatedProperty::weights ? ", times the mesh's " + std::to_string(weights) +
                                                                  " morph targets"
                                                            : std::string()) +
                     ")");
  }
  for (float v : track.values) {
    if (!std::isfinite(v)) throw SceneError(what + ": an animated value is not finite");
  }
  if (track.rotation) {
    for (size_t k = 0; k < track.times.size(); ++k) {
      const float* q = track.value(k);
      if (!(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] > 1e-12f)) {
        throw SceneError(what + ": keyframe " + std::to_string(k) + " is a zero rotation quaternion");
      }
    }
  }
  return track;
}

}  // namespace

std::vector<Animation> read_animations(const tinygltf::Model& model, const std::string& source) {
  std::vector<Animation> animations;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& in = model.animations[a];
    Animation out;
    out.name = in.name;
    const std::string where = source + ": " + describe("animation", a, in.name);
    bool first = true;
    for (size_t c = 0; c < in.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = in.channels[c];
      const std::string what = where + " channel " + std::to_string(c);
      if (channel.target_node < 0) continue;  // no target node: an extension's channel, which we ignore
      if (size_t(channel.target_node) >= model.nodes.size()) {
        throw SceneError(what + " targets node " + std::to_string(channel.target_node) + ", out of range (the file has " +
                         std::to_string(model.nodes.size()) + " nodes)");
      }
      const tinygltf::Node& node = model.nodes[size_t(channel.target_node)];
      const std::optional<AnimatedProperty> property = property_named(channel.target_path);
      if (!property) throw SceneError(what + ": unknown target path '" + channel.target_path + "'");
      if (*property != AnimatedProperty::weights && !node.matrix.empty()) {
        throw SceneError(what + " animates the " + channel.target_path + " of " +
                         describe("node", size_t(channel.target_node), node.name) +
                         ", whose transform is a matrix (glTF animates only nodes given by translation, rotation and "
                         "scale)");
      }
      if (channel.sampler < 0 || size_t(channel.sampler) >= in.samplers.size()) {
        throw SceneError(what + " names sampler " + std::to_string(channel.sampler) + ", out of range (the animation has " +
                         std::to_string(in.samplers.size()) + ")");
      }
      AnimationChannel parsed{size_t(channel.target_node), *property,
                              read_track(model, in.samplers[size_t(channel.sampler)], *property,
                                         morph_target_count(model, node),
                                         what + " (sampler " + std::to_string(channel.sampler) + ")")};
      const double start = parsed.track.times.front(), end = parsed.track.times.back();
      out.start = first ? start : std::min(out.start, start);
      out.end = first ? end : std::max(out.end, end);
      first = false;
      out.channels.push_back(std::move(parsed));
    }
    animations.push_back(std::move(out));
  }
  return animations;
}

size_t find_animation(const std::vector<std::string>& names, const std::string& name_or_index,
                      const std::string& source) {
  if (!name_or_index.empty() && name_or_index.find_first_not_of("0123456789") == std::string::npos) {
    const size_t index = std::stoul(name_or_index);
    if (index < names.size()) return index;
  }
  for (size_t a = 0; a < names.size(); ++a) {
    if (names[a] == name_or_index) return a;
  }
  std::string list;
  for (size_t a = 0; a < names.size(); ++a) {
    list += (list.empty() ? "" : ", ") + animation_label(a, names[a]);
  }
  throw SceneError(source + ": no animation '" + name_or_index + "' (the file has " +
                   (names.empty() ? std::string("none") : list) + ")");
}

std::vector<std::optional<Mat4d>> animated_local_transforms(const tinygltf::Model& model, const Animation& animation,
                                                            double t) {
  struct Trs {
    double translation[3] = {0, 0, 0}, rotation[4] = {0, 0, 0, 1}, scale[3] = {1, 1, 1};
    bool animated = false;
  };
  std::vector<Trs> poses(model.nodes.size());
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.property == AnimatedProperty::weights) continue;
    Trs& pose = poses[channel.node];
    if (!pose.animated) {
      const tinygltf::Node& node = model.nodes[channel.node];
      for (size_t i = 0; i < node.translation.size() && i < 3; ++i) pose.translation[i] = node.translation[i];
      for (size_t i = 0; i < node.rotation.size() && i < 4; ++i) pose.rotation[i] = node.rotation[i];
      for (size_t i = 0; i < node.scale.size() && i < 3; ++i) pose.scale[i] = node.scale[i];
      pose.animated = true;
    }
    float value[4];
    sample_track(channel.track, t, value);
    double* target = channel.property == AnimatedProperty::translation ? pose.translation
                     : channel.property == AnimatedProperty::rotation  ? pose.rotation
                                                                       : pose.scale;
    for (size_t c = 0; c < channel.track.components; ++c) target[c] = value[c];
  }
  std::vector<std::optional<Mat4d>> locals(model.nodes.size());
  for (size_t n = 0; n < poses.size(); ++n) {
    if (!poses[n].animated) continue;
    const Trs& p = poses[n];
    locals[n] = trs_matrix(p.translation, p.rotation, p.scale);
  }
  return locals;
}

std::vector<std::optional<std::vector<float>>> animated_morph_weights(const tinygltf::Model& model,
                                                                      const Animation& animation, double t) {
  std::vector<std::optional<std::vector<float>>> weights(model.nodes.size());
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.property != AnimatedProperty::weights) continue;
    std::vector<float>& w = weights[channel.node].emplace(channel.track.components);
    sample_track(channel.track, t, w.data());
  }
  return weights;
}

}  // namespace dacrt::gltf
