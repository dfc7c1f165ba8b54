#include "scene/gltf_model_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

namespace dacrt::gltf {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// The 12-byte GLB header (glTF 2.0 specification, "GLB File Format Specification": magic, version, length),
/// which tinygltf reads but does not check: version 1 (the old KHR_binary_glTF layout) or a length beyond the
/// file would otherwise be parsed as if they were glTF 2.0.
void check_glb_header(const std::vector<unsigned char>& bytes, const std::string& path) {
  if (bytes.size() < 12) throw SceneError(path + ": truncated GLB header (" + std::to_string(bytes.size()) + " bytes)");
  uint32_t version = 0, length = 0;
  std::memcpy(&version, bytes.data() + 4, 4);  // little-endian, as on every machine we build for
  std::memcpy(&length, bytes.data() + 8, 4);
  if (version != 2) {
    throw SceneError(path + ": GLB version " + std::to_string(version) + " (only glTF 2.0, version 2, is supported)");
  }
  if (length > bytes.size()) {
    throw SceneError(path + ": the GLB header declares " + std::to_string(length) + " bytes but the file has " +
                     std::to_string(bytes.size()) + " (truncated)");
  }
}

std::vector<unsigned char> read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError("cannot open " + path + ": it is a directory");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw SceneError("cannot open " + path + ": " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) throw SceneError("cannot open " + path + ": cannot determine its size");
  // tinygltf takes the length as unsigned int.
  if (static_cast<unsigned long long>(size) > std::numeric_limits<unsigned int>::max()) {
    throw SceneError(path + ": files of 4 GiB or more are not supported");
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw SceneError("cannot read " + path);
  }
  return bytes;
}

/// Accepts every image without decoding it, so that missing or undecodable textures do not fail the load
/// (tinygltf already only warns about missing external image files).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

/// Keeps the encoded bytes for OpenImageIO: tinygltf's own decoder (stb_image) would decode to 8 bits, know
/// fewer formats and fail the whole load on a bad image.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  // For a bufferView image tinygltf passes a pointer computed from the view without checking it against the
  // buffer, so those bytes are not touched here.
  if (image->bufferView >= 0 || bytes == nullptr || size <= 0) return true;
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

/// tinygltf looks for an external file beside the glTF file and then in the process's working folder (its
/// search paths are {base_dir, "."}). The glTF specification resolves a relative URI against the file's own
/// location only, and a service that loads uploads from a folder of its own must not read the working folder's
/// files, so a candidate outside the base folder is reported as not there. `user_data`: the base folder with a
/// trailing '/', or empty when the glTF file is in the working folder (both candidates are then the same file).
bool file_exists_below_base(const std::string& path, void* user_data) {
  const std::string& prefix = *static_cast<const std::string*>(user_data);
  if (!prefix.empty() && path.compare(0, prefix.size(), prefix) != 0) return false;
  return tinygltf::FileExists(path, nullptr);
}

}  // namespace

tinygltf::Model read_gltf_model(const std::string& path, ImageBytes images) {
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension != ".gltf" && extension != ".glb") {
    throw SceneError(path + ": unsupported file extension '" + extension + "' (expected .gltf or .glb)");
  }
  const bool binary_extension = extension == ".glb";
  std::vector<unsigned char> bytes = read_file(path);
  if (bytes.empty()) throw SceneError(path + ": the file is empty");
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const std::string base_prefix = base_dir.empty() || base_dir.back() == '/' ? base_dir : base_dir + "/";
  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks files{&file_exists_below_base, &tinygltf::ExpandFilePath, &tinygltf::ReadWholeFile,
                              &tinygltf::WriteWholeFile, const_cast<std::string*>(&base_prefix)};
  loader.SetFsCallbacks(files);
  loader.SetImageLoader(images == ImageBytes::skip ? &skip_image : &keep_encoded_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  // The content decides, not the extension: a GLB starts with the magic "glTF" (glTF 2.0 specification,
  // "GLB File Format Specification"), anything else is parsed as JSON.
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (glb) check_glb_header(bytes, path);
  try {
    if (glb) {
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                       base_dir);
    } else {
      if (binary_extension) {
        throw SceneError(path + ": not a GLB file (it does not start with the magic \"glTF\")");
      }
      ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), base_dir);
    }
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    // tinygltf catches JSON syntax errors itself, but a wrongly typed member can still escape as an exception.
    throw SceneError(path + ": invalid glTF: " + e.what());
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw SceneError(path + ": invalid glTF: " + (err.empty() ? "tinygltf gave no reason" : err));
  }
  for (const std::string& required : model.extensionsRequired) {
    // These change how geometry is stored or instanced; without them the file's triangles cannot be read.
    if (required == "KHR_draco_mesh_compression" || required == "EXT_meshopt_compression" ||
        required == "KHR_meshopt_compression" || required == "EXT_mesh_gpu_instancing") {
      throw SceneError(path + ": requires the extension " + required + ", which is not supported");
    }
  }
  return model;
}

void check_scene_mesh(const TriangleMesh& mesh, const std::string& path) {
  if (mesh.triangle_count() == 0) {
    throw SceneError(path + ": the scene has no triangles (no node of it uses a mesh with triangle primitives)");
  }
  validate_mesh(mesh, path);
}

}  // namespace dacrt::gltf
