#pragma once
// A loaded scene as the API shows it (v1::Scene): counts, bounds, the loader's warnings and the effects a
// default job would build (the same analysis render() runs, engine/render/effects.h).

#include <cstdint>
#include <string>

#include "dacrt/v1/render.pb.h"
#include "scene/render_scene.h"

namespace dacrt::server {

struct SceneIdentity {
  std::string id;
  std::string name;  ///< the scene's name (scene_name.h), or the built-in scene's name
  std::string file;  ///< the scene file's path inside the upload; empty for built-in scenes
  bool builtin = false;
  uint64_t size_bytes = 0;
  std::string created_at;
};

v1::Scene describe_scene(const RenderScene& scene, const SceneIdentity& identity);

}  // namespace dacrt::server
