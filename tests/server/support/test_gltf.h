#pragma once
// Small glTF scenes built in memory for the service tests: real files the renderer loads, so tests need no
// shared/ folder. The bytes are the same on every call (content hashes are stable).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dacrt::server::testing {

/// A file of a scene folder: its path relative to the folder, and its bytes.
using FolderFile = std::pair<std::string, std::string>;

/// A .glb: a unit quad floor (2 triangles) and a box (12 triangles) under a point light, with one camera.
std::string make_test_glb();
/// The same scene with two animations of the box over [0, seconds]: 0 "slide" (x from -0.5 to 0.5) and 1 "hop"
/// (y from 0 to 0.5), LINEAR: a frame job's scene (frames 0 to seconds x fps).
std::string make_animated_test_glb(double seconds = 10.0);
/// The same scene as a .gltf whose buffer is the external file `bin_name`; *bin receives that file's bytes.
std::string make_test_gltf(const std::string& bin_name, std::string* bin);

/// A w x h RGB PNG (a gradient; tests/image's minimal encoder).
std::string make_test_png(int width, int height);
/// `png` with its IHDR declaring width x height instead (and its CRC fixed, so readers accept the header); the
/// pixel data stays that of the original, so decoding it would fail, after allocating the declared size.
std::string png_declaring(std::string png, uint32_t width, uint32_t height);

/// The folder a glTF exporter writes (Blender, Sketchfab downloads): scene.gltf naming scene.bin and, for the
/// box's base colour, one image per entry of `image_uris` (default "textures/base.png"), written as 8 x 8 PNGs
/// at those paths unless listed in `missing`.
std::vector<FolderFile> make_exporter_folder(const std::vector<std::string>& image_uris = {"textures/base.png"},
                                             const std::vector<std::string>& missing = {});

}  // namespace dacrt::server::testing
