#pragma once
// Small glTF scenes built in memory for the service tests: real files the renderer loads, so tests need no
// shared/ folder. The bytes are the same on every call (content hashes are stable).

#include <string>

namespace dacrt::server::testing {

/// A .glb: a unit quad floor (2 triangles) and a box (12 triangles) under a point light, with one camera.
std::string make_test_glb();
/// The same scene as a .gltf whose buffer is the external file `bin_name`; *bin receives that file's bytes.
std::string make_test_gltf(const std::string& bin_name, std::string* bin);

}  // namespace dacrt::server::testing
