#include "scene/gltf_lights.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace dacrt::gltf {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::optional<PunctualLight> read_light(const tinygltf::Model& model, const LightNode& node, const std::string& source,
                                        std::vector<std::string>& warnings) {
  const std::string node_what = describe("node", node.node, model.nodes[node.node].name);
  if (node.light < 0 || static_cast<size_t>(node.light) >= model.lights.size()) {
    std::ostringstream msg;
    msg << source << ": " << node_what << " uses light " << node.light << ", out of range (the file has "
        << model.lights.size() << " KHR_lights_punctual lights)";
    throw SceneError(msg.str());
  }
  const tinygltf::Light& in = model.lights[size_t(node.light)];
  const std::string what = source + ": " + describe("light", size_t(node.light), in.name) + " on " + node_what;
  auto warn = [&](const std::string& problem) { warnings.push_back(what + ": " + problem); };

  PunctualLight light;
  light.name = in.name;
  if (in.type == "point") light.type = PunctualLight::Type::point;
  else if (in.type == "spot") light.type = PunctualLight::Type::spot;
  else if (in.type == "directional") light.type = PunctualLight::Type::directional;
  else {
    warn("type '" + in.type + "' is not point, spot or directional; the light is skipped");
    return std::nullopt;
  }

  // Colour: linear RGB in [0, 1]; intensity >= 0 (candela, or lux for directional lights); range > 0 or
  // absent (tinygltf's 0), which means infinite.
  if (!in.color.empty()) {
    if (in.color.size() != 3) {
      warn("color has " + std::to_string(in.color.size()) + " numbers, not 3; white is used");
    } else {
      float rgb[3];
      for (int c = 0; c < 3; ++c) {
        const double v = in.color[size_t(c)];
        rgb[c] = std::isfinite(v) ? float(std::fmin(std::fmax(v, 0.0), 1.0)) : 1.f;
        if (!(v >= 0.0 && v <= 1.0)) warn("color component " + number(v) + " is outside [0, 1]; clamped");
      }
      light.color = {rgb[0], rgb[1], rgb[2]};
    }
  }
  if (std::isfinite(in.intensity) && in.intensity >= 0.0) {
    light.intensity = float(in.intensity);
  } else {
    warn("intensity " + number(in.intensity) + " is not finite and >= 0; 1 is used");
  }
  if (std::isfinite(in.range) && in.range >= 0.0) {
    light.range = float(in.range);
  } else {
    warn("range " + number(in.range) + " is not finite and > 0; the range is infinite");
  }
  if (light.type == PunctualLight::Type::spot) {
    // 0 <= innerConeAngle < outerConeAngle <= pi/2. The inner angle is kept strictly below the outer one, so
    // that the smooth falloff between their cosines never divides by zero.
    const double half_pi = std::numbers::pi / 2;
    double outer = in.spot.outerConeAngle, inner = in.spot.innerConeAngle;
    if (!(outer > 0.0 && outer <= half_pi)) {
      warn("spot.outerConeAngle " + number(outer) + " is outside (0, pi/2]; pi/4 is used");
      outer = std::numbers::pi / 4;
    }
    if (!(inner >= 0.0 && inner < outer)) {
      warn("spot.innerConeAngle " + number(inner) + " is outside [0, outerConeAngle); it is clamped into it");
      inner = std::isfinite(inner) && inner > 0.0 ? std::nextafter(float(outer), 0.f) : 0.0;
    }
    light.outer_cone_angle = float(outer);
    light.inner_cone_angle = std::fmin(float(inner), std::nextafter(float(outer), 0.f));
  }

  light.position = node.world.point({0.f, 0.f, 0.f});
  const Vec3f direction = node.world.vector({0.f, 0.f, -1.f});
  const bool needs_direction = light.type != PunctualLight::Type::point;
  if (!is_finite(light.position) ||
      (needs_direction && (!is_finite(direction) || !(max_abs_component(direction) > 0.f)))) {
    throw SceneError(what + ": the node's transform gives no finite " +
                     (needs_direction ? std::string("position and direction") : std::string("position")));
  }
  if (needs_direction) {
    // Normalised in double: a node scaled by 1e-30 still has a direction.
    const double s = max_abs_component(direction);
    const double x = direction.x / s, y = direction.y / s, z = direction.z / s;
    const double len = std::sqrt(x * x + y * y + z * z);
    light.direction = {float(x / len), float(y / len), float(z / len)};
  }
  return light;
}

}  // namespace dacrt::gltf
