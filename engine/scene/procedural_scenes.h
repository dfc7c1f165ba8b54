#pragma once
// The project's own scenes, generated in code so that tests, benchmarks and CI never depend on downloaded
// files. Each stands in for one of the seed paper's workloads (Nabata et al. 2013, Sec. 5) in size and in the
// kind of rays it produces, and carries a camera placed inside or above it:
//   hall     ~75K triangles, closed (every camera ray hits): a vaulted nave, like Sibenik cathedral;
//   atrium  ~262K triangles, a courtyard open to the sky inside two storeys of arcades, like Sponza;
//   terrain   ~1M triangles, open: a fractal landscape with rocks and trees, the upper image mostly sky.
// Generation is deterministic (fixed seeds, no std::random_device): two calls give identical meshes.

#include <string>
#include <vector>

#include "scene/loaded_scene.h"

namespace dacrt {

/// {"hall", "atrium", "terrain"}, in order of size.
std::vector<std::string> procedural_scene_names();

/// Builds the named scene (validated, camera_from_file = false). Throws std::invalid_argument naming the valid
/// names for any other name.
LoadedScene make_procedural_scene(const std::string& name);

}  // namespace dacrt
