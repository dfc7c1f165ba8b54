#pragma once
// Internal to engine/scene: reading a .gltf or .glb file into a tinygltf::Model, and the checks every glTF
// loader shares, so that the geometry loader and the render-scene loader refuse the same bad files with the
// same SceneError messages.

#include <string>

#include <tiny_gltf.h>

#include "scene/triangle_mesh.h"

namespace dacrt::gltf {

/// What becomes of the file's images while parsing.
enum class ImageBytes {
  skip,  ///< nothing is kept (geometry needs no pixels, so a broken texture cannot fail the load)
  /// Image::image holds the encoded file bytes (PNG, JPEG...) of data-URI and external images, for
  /// OpenImageIO to decode; images in a bufferView are left empty (read them with buffer_view_bytes, which
  /// checks the range tinygltf does not). A missing external file leaves Image::image empty, uri set.
  keep_encoded,
};

/// Checks the extension (.gltf or .glb, any case), reads and parses the file and refuses required extensions
/// that change how geometry is stored. External buffers and images are read from the file's folder only (not
/// also from the working folder, as tinygltf would). Throws SceneError naming the file.
tinygltf::Model read_gltf_model(const std::string& path, ImageBytes images);

/// Throws SceneError when the scene has no triangles, else validate_mesh's errors.
void check_scene_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace dacrt::gltf
