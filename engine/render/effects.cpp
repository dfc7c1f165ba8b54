#include "render/effects.h"

#include <string>

#include "rays/ray_generation.h"

namespace dacrt {
namespace {

bool rgb_black(const float* c) { return !(c[0] > 0.f || c[1] > 0.f || c[2] > 0.f); }

/// Whether some direction pair has f > 0 for this material (glTF Appendix B): the metal lobe always reflects at
/// grazing angles (Schlick's (1 - cos)^5 even for a black base colour), the dielectric lobe reflects whenever
/// its IOR differs from 1, and its diffuse/transmission part needs a non-black base colour.
bool can_scatter(const Material& m) {
  if (m.unlit) return false;  // KHR_materials_unlit: shows its colour, reflects nothing
  const bool metal_part = m.metallic > 0.f;
  const bool dielectric_part = m.metallic < 1.f || m.metallic_roughness_texture.present();
  return metal_part || (dielectric_part && (m.ior != 1.f || !rgb_black(m.base_color)));
}

bool can_cut(const Material& m) {
  switch (m.alpha_mode) {
    case AlphaMode::opaque:
      return false;
    case AlphaMode::mask:
      return m.base_color[3] < m.alpha_cutoff || (m.base_color_texture.present() && m.alpha_cutoff > 0.f);
    case AlphaMode::blend:
      return m.base_color[3] < 1.f || m.base_color_texture.present();
  }
  return false;
}

std::string plural(size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

struct SceneFacts {
  size_t punctual = 0;            ///< lights with non-zero intensity and colour
  size_t emissive_triangles = 0;  ///< non-degenerate triangles of emissive materials
  size_t scattering_materials = 0, transmissive = 0, cutting = 0, culled = 0, textured = 0, normal_mapped = 0;
  size_t used_materials = 0;
};

SceneFacts gather(const RenderScene& scene) {
  SceneFacts f;
  std::vector<char> used(scene.materials.size(), 0);
  for (size_t t = 0; t < scene.triangle_material.size(); ++t) {
    const uint32_t m = scene.triangle_material[t];
    if (m >= used.size()) continue;
    used[m] = 1;
    if (scene.materials[m].is_emissive() && geometric_normal(scene.mesh, t) != Vec3f{}) ++f.emissive_triangles;
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    if (!used[i]) continue;
    const Material& m = scene.materials[i];
    ++f.used_materials;
    if (can_scatter(m)) ++f.scattering_materials;
    if (m.transmission > 0.f && (m.metallic < 1.f || m.metallic_roughness_texture.present())) ++f.transmissive;
    if (can_cut(m)) ++f.cutting;
    if (scene.culls_back_of(m)) ++f.culled;
    if (m.base_color_texture.present() || m.metallic_roughness_texture.present() || m.normal_texture.present() ||
        m.emissive_texture.present() || m.transmission_texture.present()) {
      ++f.textured;
    }
    if (m.normal_texture.present() && m.normal_scale != 0.f && !scene.uvs.empty()) ++f.normal_mapped;
  }
  for (const PunctualLight& l : scene.lights) {
    if (l.intensity > 0.f && (l.color.x > 0.f || l.color.y > 0.f || l.color.z > 0.f)) ++f.punctual;
  }
  return f;
}

}  // namespace

bool scene_emits_light(const RenderScene& scene) {
  const SceneFacts f = gather(scene);
  return f.punctual + f.emissive_triangles > 0;
}

EffectSet analyze_effects(const RenderScene& scene, const RenderSettings& settings, bool environment_emits) {
  const SceneFacts f = gather(scene);
  EffectSet e;
  std::vector<EffectDecision> d;

  // Depth: nothing to gather (no emitter of any kind) or nothing that scatters means one segment is enough.
  const bool anything_emits = f.punctual + f.emissive_triangles > 0 || environment_emits;
  std::string depth_reason;
  if (settings.bounces == 0) {
    e.max_depth = 0;
    depth_reason = "bounces = 0: only emitters and the environment seen directly";
  } else if (!anything_emits) {
    e.max_depth = 0;
    depth_reason = "nothing emits light (no lights, no emissive surfaces, black environment): paths carry no "
                   "radiance beyond the first hit";
  } else if (f.scattering_materials == 0) {
    e.max_depth = 0;
    depth_reason = "no material reflects or transmits light";
  } else {
    e.max_depth = settings.bounces;
    depth_reason = "up to " + plural(size_t(settings.bounces), "bounce") + " (settings.bounces); " +
                   plural(f.scattering_materials, "material") + " of " + std::to_string(f.used_materials) +
                   " can scatter";
  }
  const bool bounces = e.max_depth > 0;

  e.punctual_lights = bounces && f.punctual > 0;
  e.emissive_lights = bounces && f.emissive_triangles > 0;
  e.direct_lighting = e.punctual_lights || e.emissive_lights;
  std::string direct_reason;
  if (e.direct_lighting) {
    direct_reason = plural(f.punctual, "punctual light") + ", " + plural(f.emissive_triangles, "emissive triangle") +
                    (e.emissive_lights ? " (MIS with BSDF hits)" : "");
  } else if (!bounces) {
    direct_reason = "no bounces: " + depth_reason;
  } else {
    direct_reason = "no punctual lights and no emissive surfaces";
    if (environment_emits) direct_reason += " (the environment is gathered by escaping paths)";
  }

  e.emission = f.emissive_triangles > 0;
  const std::string emission_reason =
      e.emission ? plural(f.emissive_triangles, "emissive triangle") : "no material is emissive";
  e.environment = environment_emits;
  const std::string environment_reason =
      environment_emits ? (settings.environment_map.empty() ? "constant environment" : "environment map '" +
                                                                                            settings.environment_map + "'")
                        : "the environment is black";

  e.transmission = bounces && f.transmissive > 0;
  const std::string transmission_reason =
      f.transmissive == 0 ? "no material is transmissive"
                          : (bounces ? plural(f.transmissive, "transmissive material")
                                     : "transmissive materials, but no bounces: " + depth_reason);

  // Back-face culling of single-sided glTF materials goes through the same continuation rays as cut-outs, so
  // that it is the renderer's, identical for every tracer.
  e.alpha_test = f.cutting + f.culled > 0;
  std::string alpha_reason =
      f.cutting > 0 ? plural(f.cutting, "MASK/BLEND material") + " that can cut away"
                    : "no MASK/BLEND material can cut away (opaque, or alpha never below the cutoff)";
  if (f.culled > 0) alpha_reason += "; " + plural(f.culled, "single-sided material") + " culled from behind";

  e.textures = f.textured > 0;
  const std::string texture_reason = e.textures ? plural(f.textured, "textured material") : "no material has a texture";

  e.normal_mapping = f.normal_mapped > 0 && (bounces || settings.aovs);
  const std::string normal_reason =
      f.normal_mapped == 0 ? "no material has a normal texture (with UVs and a non-zero scale)"
                           : (e.normal_mapping ? plural(f.normal_mapped, "normal-mapped material")
                                               : "normal maps, but no bounces and no AOVs use shading normals");

  e.russian_roulette = e.max_depth >= 3;
  const std::string roulette_reason = e.russian_roulette ? "paths may be longer than 2 bounces"
                                                         : "at most 2 bounces: roulette starts after bounce 2";

  const int analysed_depth = e.max_depth;
  if (settings.force_all_effects) {
    e.max_depth = settings.bounces;
    e.direct_lighting = e.punctual_lights = e.emissive_lights = true;
    e.emission = e.environment = e.transmission = e.alpha_test = e.textures = e.normal_mapping = true;
    e.russian_roulette = e.max_depth >= 3;
  }
  const std::string forced = settings.force_all_effects ? "forced by force_all_effects; the analysis: " : "";
  auto add = [&](const char* name, bool enabled, const std::string& reason) {
    d.push_back({name, enabled, forced + reason});
  };
  add("direct_lighting", e.direct_lighting, direct_reason);
  add("emission", e.emission, emission_reason);
  add("environment", e.environment, environment_reason);
  add("transmission", e.transmission, transmission_reason);
  add("alpha_test", e.alpha_test, alpha_reason);
  add("textures", e.textures, texture_reason);
  add("normal_mapping", e.normal_mapping, normal_reason);
  add("bounces", e.max_depth > 0,
      "max depth " + std::to_string(analysed_depth) + ": " + depth_reason +
          (settings.force_all_effects ? " (forced to " + std::to_string(e.max_depth) + ")" : ""));
  add("russian_roulette", e.russian_roulette, roulette_reason);
  add("aovs", settings.aovs, settings.aovs ? "requested (settings.aovs)" : "not requested");
  e.decisions = std::move(d);
  return e;
}

}  // namespace dacrt
