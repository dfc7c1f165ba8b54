#include "server/core/scene_description.h"

#include "render/effects.h"
#include "render/render_settings.h"

namespace dacrt::server {
namespace {

void set_vec3(v1::Vec3& out, const Vec3f& v) {
  out.set_x(v.x);
  out.set_y(v.y);
  out.set_z(v.z);
}

}  // namespace

v1::Scene describe_scene(const RenderScene& scene, const SceneIdentity& identity) {
  v1::Scene out;
  out.set_id(identity.id);
  out.set_name(identity.name);
  out.set_builtin(identity.builtin);
  out.set_triangles(scene.mesh.triangle_count());
  const BBox3f bounds = scene.mesh.bounds();
  set_vec3(*out.mutable_bounds()->mutable_min(), bounds.lo);
  set_vec3(*out.mutable_bounds()->mutable_max(), bounds.hi);
  // A default job: RenderSettings' defaults are the service's (bounces 4), with a black environment.
  const EffectSet effects = analyze_effects(scene, RenderSettings{}, /*environment_emits=*/false);
  for (const EffectDecision& decision : effects.decisions) {
    v1::Effect& effect = *out.add_effects();
    effect.set_name(decision.name);
    effect.set_enabled(decision.enabled);
    effect.set_reason(decision.reason);
  }
  out.set_materials(uint32_t(scene.materials.size()));
  out.set_lights(uint32_t(scene.lights.size()));
  out.set_cameras(uint32_t(scene.cameras.size()));
  out.set_textures(uint32_t(scene.textures.size()));
  out.set_size_bytes(identity.size_bytes);
  for (const std::string& warning : scene.warnings) out.add_warnings(warning);
  out.set_created_at(identity.created_at);
  out.set_file(identity.file);
  return out;
}

}  // namespace dacrt::server
