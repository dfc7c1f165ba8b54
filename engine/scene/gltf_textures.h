#pragma once
// Internal to engine/scene: the textures the materials of a glTF file use, decoded by OpenImageIO
// (read_image_from_memory) from the bytes tinygltf kept (gltf::ImageBytes::keep_encoded). Nothing about a
// texture is an error: a bad reference, a missing file or undecodable bytes give a warning and slot -1, so the
// material falls back to its factor.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "image/image.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt::gltf {

/// How a slot's texels are encoded (glTF 2.0 specification, "Materials": base colour and emissive textures are
/// sRGB, metallic-roughness, normal, occlusion and transmission textures hold linear data).
enum class TexelEncoding { srgb, linear };

/// The sRGB transfer function inverted (IEC 61966-2-1): the linear value of an encoded value in [0, 1].
float srgb_to_linear(float encoded);

class TextureTable {
 public:
  /// Warnings go to `warnings`; the references must outlive the table.
  TextureTable(const tinygltf::Model& model, const std::string& source, std::vector<std::string>& warnings,
               TextureLimits limits = {})
      : model_(model), source_(source), warnings_(warnings), limits_(limits) {}

  /// The slot for a material's texture reference (a glTF textureInfo: texture index, texCoord set, and its
  /// KHR_texture_transform object, a null Value when it has none), with the texture's sampler. `what` names
  /// the user in warnings ("material 2 ('floor') baseColorTexture"). The index is provisional until decode().
  TextureSlot request(int texture_index, int tex_coord, const tinygltf::Value& texture_transform,
                      TexelEncoding encoding, const std::string& what);

  /// Decodes each requested image once and returns one texture per (image, encoding) pair: colour textures
  /// converted from sRGB to linear in RGB (alpha is linear already), data textures as stored. Images that
  /// cannot be read, or whose declared size is over the TextureLimits (checked from the header before
  /// decoding, images in file order), get a warning; the slots in `materials` that used them become -1 and the
  /// others are renumbered to the returned textures.
  std::vector<ImageRGBA> decode(std::vector<Material>& materials);

 private:
  struct Request {
    size_t image;
    TexelEncoding encoding;
    std::vector<std::string> users;
  };
  /// The image's encoded bytes and a name for OpenImageIO's messages; false with `problem` set when there
  /// are none.
  bool image_bytes(size_t image, const unsigned char*& data, size_t& size, std::string& name, std::string& problem);
  void warn(const std::string& what, const std::string& problem) const;
  /// The glTF sampler `index` (-1: the default sampler), unknown enum values replaced with a warning.
  TextureSampling sampling(int index, const std::string& what) const;
  /// KHR_texture_transform's offset, rotation and scale as a matrix, and its texCoord override.
  void read_texture_transform(const tinygltf::Value& extension, TextureSlot& slot, const std::string& what) const;
  /// Why an image of this header, decoded into `copies` textures, does not fit the limits; empty when it does.
  std::string over_limits(const ImageHeader& header, size_t copies) const;

  const tinygltf::Model& model_;
  const std::string& source_;
  std::vector<std::string>& warnings_;
  TextureLimits limits_;
  uint64_t decoded_bytes_ = 0;  ///< of the textures decoded so far
  std::vector<Request> requests_;                    ///< indexed by provisional texture index
  std::map<std::pair<size_t, TexelEncoding>, int> by_image_;  ///< (image, encoding) -> provisional index
};

}  // namespace dacrt::gltf
