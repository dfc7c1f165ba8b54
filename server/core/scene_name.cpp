#include "server/core/scene_name.h"

#include <algorithm>
#include <cctype>

#include "server/core/message_text.h"
#include "server/core/upload_path.h"

namespace dacrt::server {
namespace {

std::string base_name(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// "scene.gltf", "Scene.glb", "scene.zip": the name exporters and model sites give every file.
bool is_generic(const std::string& file_name) {
  std::string stem = file_name.substr(0, file_name.find('.'));
  std::transform(stem.begin(), stem.end(), stem.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return stem == "scene";
}

/// Code points of UTF-8 text: every byte that does not continue a sequence starts one.
size_t character_count(const std::string& text) {
  return size_t(std::count_if(text.begin(), text.end(), [](char c) { return (uint8_t(c) & 0xC0) != 0x80; }));
}

std::string cut_to_limit(std::string name) {
  size_t characters = 0, end = 0;
  for (; end < name.size(); ++end) {
    if ((uint8_t(name[end]) & 0xC0) != 0x80 && ++characters > kMaxSceneNameCharacters) break;
  }
  name.resize(end);
  while (!name.empty() && name.back() == ' ') name.pop_back();
  return name;
}

}  // namespace

std::string scene_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (!is_valid_utf8(name)) return "is not valid UTF-8";
  if (const size_t characters = character_count(name); characters > kMaxSceneNameCharacters) {
    return "is " + std::to_string(characters) + " characters long (at most " +
           std::to_string(kMaxSceneNameCharacters) + ")";
  }
  for (size_t i = 0; i < name.size(); ++i) {
    const uint8_t c = uint8_t(name[i]);
    const bool c1 = c == 0xC2 && i + 1 < name.size() && uint8_t(name[i + 1]) >= 0x80 && uint8_t(name[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7F || c1) return "contains a control character (only printable text is allowed)";
  }
  if (name.front() == ' ' || name.back() == ' ') return "starts or ends with a space";
  return {};
}

std::string default_scene_name(const std::string& archive_name, const std::string& scene_path) {
  if (!archive_name.empty() && !is_generic(base_name(archive_name))) return cut_to_limit(base_name(archive_name));
  const std::string file = base_name(scene_path);
  const std::string folder = upload_path_folder(scene_path);
  if (is_generic(file) && !folder.empty()) return cut_to_limit(base_name(folder));
  return cut_to_limit(file);
}

}  // namespace dacrt::server
