#include "scene_naming.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace dacrt::bench {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The same test as load_scene (scene/scene_source.cpp): a .gltf or .glb ending, any case, is a file.
bool is_file_scene(const std::string& s) {
  const std::string l = lower(s);
  return l.ends_with(".gltf") || l.ends_with(".glb");
}

std::string join(const std::vector<std::string>& parts, size_t from) {
  std::string out;
  for (size_t k = from; k < parts.size(); ++k) out += (k > from ? "/" : "") + parts[k];
  return out;
}

/// A scene and the names it can take, shortest first: path suffixes without the extension, then with it, then
/// the whole path. A procedural scene has one name.
struct Candidate {
  bool file = false;
  std::string key;                  // what makes two arguments the same scene
  std::vector<std::string> names;   // never empty; the last is `key` for a file
  size_t level = 0;                 // index into names

  const std::string& name() const { return names[level]; }
  bool exhausted() const { return level + 1 >= names.size(); }
};

Candidate make_candidate(const std::string& scene) {
  Candidate c;
  if (!is_file_scene(scene)) {
    c.key = scene;
    c.names = {scene};
    return c;
  }
  c.file = true;
  const std::filesystem::path path = std::filesystem::path(scene).lexically_normal();
  c.key = path.generic_string();
  // The folders up to the first "..", "." or the root: those say something about the scene.
  std::vector<std::string> folders;
  for (std::filesystem::path dir = path.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const std::string folder = dir.filename().string();
    if (folder.empty() || folder == "." || folder == ".." || dir == dir.root_path()) break;
    folders.insert(folders.begin(), folder);
  }
  const std::string stem = path.stem().string(), filename = path.filename().string();
  // scene.gltf / scene.glb (the glTF sample layout): the stem says nothing, the folder does.
  const bool named_by_folder = lower(stem) == "scene" && !folders.empty();
  std::vector<std::string> with_stem = folders, with_filename = folders;
  with_stem.push_back(stem);
  with_filename.push_back(filename);
  for (size_t k = folders.size() + 1; k-- > 0;) {  // k = how many folders are left out
    if (named_by_folder) {
      if (k < folders.size()) c.names.push_back(join(folders, k));
    } else {
      c.names.push_back(join(with_stem, k));
    }
  }
  for (size_t k = folders.size() + 1; k-- > 0;) {
    if (!named_by_folder || k < folders.size()) c.names.push_back(join(with_filename, k));
  }
  c.names.push_back(c.key);
  return c;
}

}  // namespace

std::vector<SceneLabel> label_scenes(const std::vector<std::string>& scenes) {
  std::vector<Candidate> candidates;
  std::map<std::string, std::string> seen;  // key -> argument
  for (const std::string& scene : scenes) {
    Candidate c = make_candidate(scene);
    if (const auto [it, inserted] = seen.emplace(c.key, scene); !inserted) {
      throw std::invalid_argument("--scene: '" + scene + "' is given twice" +
                                  (it->second == scene ? std::string() : " (as '" + it->second + "')"));
    }
    candidates.push_back(std::move(c));
  }
  // Lengthen every name that collides, one step at a time, until none does. This ends: the keys are distinct, so
  // once every colliding file is exhausted (named by its whole path) the names are distinct too.
  while (true) {
    std::map<std::string, std::vector<size_t>> by_name;
    for (size_t i = 0; i < candidates.size(); ++i) by_name[candidates[i].name()].push_back(i);
    bool collided = false, lengthened = false;
    std::string collision;
    for (const auto& [name, members] : by_name) {
      if (members.size() < 2) continue;
      collided = true;
      collision = name;
      for (const size_t i : members) {
        Candidate& c = candidates[i];
        if (c.exhausted()) continue;
        lengthened = true;
        ++c.level;
      }
    }
    if (!collided) break;
    if (!lengthened) throw std::logic_error("label_scenes: '" + collision + "' cannot be made unique");
  }
  std::vector<SceneLabel> labels;
  for (size_t i = 0; i < candidates.size(); ++i) {
    SceneLabel label{candidates[i].name(), std::nullopt};
    if (candidates[i].file) label.file = scenes[i];
    labels.push_back(std::move(label));
  }
  return labels;
}

}  // namespace dacrt::bench
