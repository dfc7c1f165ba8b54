#pragma once
// "Simulate only the effects a scene calls for": before rendering, the scene and the job are analysed into the
// set of path-tracer stages that can change the image. A stage that is left out would only ever have
// multiplied by one or added zero (no lights: no shadow rays; nothing transmissive: no refraction lobe; ...),
// so leaving it out changes the image by nothing beyond noise, which the tests check against a forced render.

#include <string>
#include <vector>

#include "render/render_settings.h"
#include "render/render_statistics.h"
#include "scene/render_scene.h"

namespace dacrt {

struct EffectSet {
  bool direct_lighting = false;  ///< next-event estimation and its shadow rays
  bool punctual_lights = false;  ///< ... towards KHR_lights_punctual lights
  bool emissive_lights = false;  ///< ... towards emissive triangles (with MIS against BSDF hits)
  bool emission = false;         ///< emissive surfaces seen by a ray add their radiance
  bool environment = false;      ///< escaping rays add the environment's radiance
  bool transmission = false;     ///< the refraction lobe of KHR_materials_transmission
  bool alpha_test = false;       ///< MASK / BLEND cut-outs (continuation rays through cut-away hits)
  bool textures = false;         ///< texture lookups (else the material factors alone)
  bool normal_mapping = false;   ///< normal textures perturb the shading normal
  bool russian_roulette = false; ///< probabilistic path termination after bounce 2
  int max_depth = 0;             ///< bounces actually traced (<= settings.bounces)
  std::vector<EffectDecision> decisions;  ///< every stage above with `enabled` and the reason, for statistics
};

/// Whether anything in the scene itself emits: a punctual light of non-zero intensity and colour, or an
/// emissive surface (the environment aside).
bool scene_emits_light(const RenderScene& scene);

/// Analyses scene + settings. `environment_emits`: whether the job's environment (constant and map) is
/// anything but black. With settings.force_all_effects every stage is enabled and max_depth = settings.bounces;
/// the reasons then say what the analysis would have decided.
EffectSet analyze_effects(const RenderScene& scene, const RenderSettings& settings, bool environment_emits);

}  // namespace dacrt
