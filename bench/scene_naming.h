#pragma once
// The names dacrt-bench prints and writes for the scenes of one run. The engine names a file scene by its stem
// (LoadedScene::name), so a/scene.gltf and b/scene.gltf would both be "scene" and their rows would merge in the
// table; here every scene of a run gets a name of its own.

#include <optional>
#include <string>
#include <vector>

namespace dacrt::bench {

struct SceneLabel {
  std::string name;                 ///< unique among the run's scenes; the "scene" of the table and the JSON
  std::optional<std::string> file;  ///< the path as given on the command line; none for a procedural scene
};

/// One label per argument of --scene, in order. A procedural name (anything not ending in .gltf/.glb, any case)
/// is its own name. A file is named by the shortest suffix of its path, without the extension, that no other
/// scene of the run has: "bunny" for scenes/bunny.glb, "a/bunny" and "b/bunny" when both are given. A file whose
/// stem is "scene" (scene.gltf, scene.glb: the glTF sample layout) is named by its folder instead, so
/// a/scene.gltf and b/scene.gltf are "a" and "b". When the extension-less suffixes run out (foo.glb beside
/// foo.gltf, or a file named like a procedural scene with no folder to add), the path as given, extension and
/// all, is the name. Throws std::invalid_argument when one scene is given twice (the same procedural name, or
/// two paths that are the same after lexical normalisation: "x/../a.glb" and "a.glb").
std::vector<SceneLabel> label_scenes(const std::vector<std::string>& scenes);

}  // namespace dacrt::bench
