#include "scene/scene_source.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "scene/gltf_geometry_loader.h"
#include "scene/procedural_scenes.h"

namespace dacrt {
namespace {

bool ends_with_ignoring_case(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
}

}  // namespace

LoadedScene load_scene(const std::string& name_or_path, int camera_index) {
  if (ends_with_ignoring_case(name_or_path, ".gltf") || ends_with_ignoring_case(name_or_path, ".glb")) {
    return load_gltf_geometry(name_or_path, camera_index);
  }
  const std::vector<std::string> names = procedural_scene_names();
  if (std::find(names.begin(), names.end(), name_or_path) == names.end()) {
    std::string valid;
    for (const std::string& name : names) valid += ", " + name;
    throw std::invalid_argument("unknown scene '" + name_or_path +
                                "': expected a .gltf or .glb file path or one of the procedural scenes" +
                                valid.substr(1));
  }
  if (camera_index != -1 && camera_index != 0) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) + " is out of range: procedural scene '" +
                                name_or_path + "' has one camera (use -1 or 0)");
  }
  return make_procedural_scene(name_or_path);
}

}  // namespace dacrt
