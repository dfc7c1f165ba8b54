#include "scene/procedural_scenes.h"

#include <stdexcept>

#include "scene/procedural_scene_parts.h"

namespace dacrt {

std::vector<std::string> procedural_scene_names() { return {"hall", "atrium", "terrain"}; }

LoadedScene make_procedural_scene(const std::string& name) {
  LoadedScene scene;
  if (name == "hall") scene = procedural::make_hall();
  else if (name == "atrium") scene = procedural::make_atrium();
  else if (name == "terrain") scene = procedural::make_terrain();
  else {
    std::string valid;
    for (const std::string& known : procedural_scene_names()) valid += (valid.empty() ? "" : ", ") + known;
    throw std::invalid_argument("unknown procedural scene '" + name + "': valid names are " + valid);
  }
  scene.name = name;
  scene.camera_from_file = false;
  validate_mesh(scene.mesh, "procedural scene '" + name + "'");
  return scene;
}

}  // namespace dacrt
