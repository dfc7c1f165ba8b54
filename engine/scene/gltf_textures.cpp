#include "scene/gltf_textures.h"

#include <array>
#include <cmath>
#include <exception>

#include "image/image_io.h"
#include "scene/gltf_accessor_reader.h"
#include "scene/gltf_scene_graph.h"

namespace dacrt::gltf {
namespace {

/// File name extension for an image's MIME type, so that OpenImageIO's messages read naturally.
std::string extension_for(const std::string& mime_type) {
  if (mime_type == "image/png") return ".png";
  if (mime_type == "image/jpeg") return ".jpg";
  if (mime_type == "image/webp") return ".webp";
  if (mime_type == "image/ktx2") return ".ktx2";
  return "";
}

/// An image's source index: `source`, else that of EXT_texture_webp or KHR_texture_basisu (whose images
/// OpenImageIO may or may not decode; failing that is a warning like any bad image).
int texture_source(const tinygltf::Texture& texture) {
  if (texture.source >= 0) return texture.source;
  for (const char* extension : {"EXT_texture_webp", "KHR_texture_basisu"}) {
    const auto found = texture.extensions.find(extension);
    if (found != texture.extensions.end() && found->second.IsObject() && found->second.Has("source") &&
        found->second.Get("source").IsInt()) {
      return found->second.Get("source").Get<int>();
    }
  }
  return -1;
}

/// srgb_to_linear of k / 255 for every k: 8-bit textures (nearly all of them) are converted by table lookup.
const std::array<float, 256>& srgb_8bit_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int k = 0; k < 256; ++k) t[size_t(k)] = srgb_to_linear(float(k) / 255.f);
    return t;
  }();
  return table;
}

void convert_srgb_to_linear(ImageRGBA& image) {
  const std::array<float, 256>& table = srgb_8bit_table();
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    for (size_t c = 0; c < 3; ++c) {
      float& v = image.pixels[i + c];
      // read_image gives 8-bit values as k / 255 exactly; anything else (16-bit, float) takes the formula.
      const float scaled = v * 255.f;
      const float k = std::round(scaled);
      v = (k == scaled && k >= 0.f && k <= 255.f) ? table[size_t(k)] : srgb_to_linear(v);
    }
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : ", ") + items[i];
  return out;
}

}  // namespace

float srgb_to_linear(float encoded) {
  // Piecewise: a linear toe below 0.04045, the 2.4 power above it (IEC 61966-2-1).
  if (!(encoded > 0.04045f)) return encoded / 12.92f;
  return float(std::pow((double(encoded) + 0.055) / 1.055, 2.4));
}

void TextureTable::warn(const std::string& what, const std::string& problem) const {
  warnings_.push_back(source_ + ": " + what + ": " + problem);
}

TextureSampling TextureTable::sampling(int index, const std::string& what) const {
  TextureSampling s;
  if (index < 0) return s;  // glTF: "When undefined, a sampler with repeat wrapping and auto filtering"
  if (size_t(index) >= model_.samplers.size()) {
    warn(what, "sampler " + std::to_string(index) + " is out of range (the file has " +
                   std::to_string(model_.samplers.size()) + " samplers); the default sampler is used");
    return s;
  }
  const tinygltf::Sampler& in = model_.samplers[size_t(index)];
  auto wrap = [&](int mode, const char* property) {
    switch (mode) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureWrap::repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::clamp_to_edge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::mirrored_repeat;
      default:
        warn(what, describe("sampler", size_t(index), in.name) + " " + property + " " + std::to_string(mode) +
                       " is not REPEAT, CLAMP_TO_EDGE or MIRRORED_REPEAT; REPEAT is used");
        return TextureWrap::repeat;
    }
  };
  s.wrap_s = wrap(in.wrapS, "wrapS");
  s.wrap_t = wrap(in.wrapT, "wrapT");
  switch (in.magFilter) {
    case -1: break;  // undefined: LINEAR, as the Khronos sample viewer does
    case TINYGLTF_TEXTURE_FILTER_NEAREST: s.mag = TextureFilter::nearest; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: s.mag = TextureFilter::linear; break;
    default:
      warn(what, describe("sampler", size_t(index), in.name) + " magFilter " + std::to_string(in.magFilter) +
                     " is not NEAREST or LINEAR; LINEAR is used");
  }
  switch (in.minFilter) {
    case -1: break;  // undefined: LINEAR_MIPMAP_LINEAR (trilinear)
    case TINYGLTF_TEXTURE_FILTER_NEAREST: s.min = TextureFilter::nearest, s.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: s.min = TextureFilter::linear, s.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      s.min = TextureFilter::nearest, s.between_levels = TextureFilter::nearest;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      s.min = TextureFilter::linear, s.between_levels = TextureFilter::nearest;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      s.min = TextureFilter::nearest, s.between_levels = TextureFilter::linear;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: break;
    default:
      warn(what, describe("sampler", size_t(index), in.name) + " minFilter " + std::to_string(in.minFilter) +
                     " is not a glTF filter; LINEAR_MIPMAP_LINEAR is used");
  }
  return s;
}

void TextureTable::read_texture_transform(const tinygltf::Value& extension, TextureSlot& slot,
                                          const std::string& what) const {
  if (!extension.IsObject()) {
    warn(what, "KHR_texture_transform is not an object; the texture is applied untransformed");
    return;
  }
  auto number = [&](const tinygltf::Value& v, double fallback, const char* property) {
    if (v.IsNumber() && std::isfinite(v.GetNumberAsDouble())) return float(v.GetNumberAsDouble());
    warn(what, std::string("KHR_texture_transform.") + property + " is not a finite number; " +
                   std::to_string(fallback) + " is used");
    return float(fallback);
  };
  auto pair = [&](const char* key, float fallback, float out[2]) {
    out[0] = out[1] = fallback;
    if (!extension.Has(key)) return;
    const tinygltf::Value& v = extension.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 2) {
      warn(what, std::string("KHR_texture_transform.") + key + " is not an array of 2 numbers; the default is used");
      return;
    }
    for (int k = 0; k < 2; ++k) out[k] = number(v.Get(k), fallback, key);
  };
  float offset[2], scale[2];
  pair("offset", 0.f, offset);
  pair("scale", 1.f, scale);
  const float rotation = extension.Has("rotation") ? number(extension.Get("rotation"), 0.0, "rotation") : 0.f;
  slot.transform = make_uv_transform(offset[0], offset[1], rotation, scale[0], scale[1]);
  // "texCoord: Overrides the textureInfo texCoord value if supplied."
  if (extension.Has("texCoord")) {
    const tinygltf::Value& t = extension.Get("texCoord");
    if (t.IsInt() && t.Get<int>() >= 0) {
      slot.tex_coord = t.Get<int>();
    } else {
      warn(what, "KHR_texture_transform.texCoord is not a non-negative integer; texCoord " +
                     std::to_string(slot.tex_coord) + " is used");
    }
  }
}

TextureSlot TextureTable::request(int texture_index, int tex_coord, const tinygltf::Value& texture_transform,
                                  TexelEncoding encoding, const std::string& what) {
  TextureSlot slot;
  if (texture_index < 0 || static_cast<size_t>(texture_index) >= model_.textures.size()) {
    warn(what, "texture " + std::to_string(texture_index) + " is out of range (the file has " +
                   std::to_string(model_.textures.size()) + " textures); the factor is used instead");
    return slot;
  }
  if (tex_coord < 0) {
    warn(what, "texCoord " + std::to_string(tex_coord) + " is negative; TEXCOORD_0 is used");
    tex_coord = 0;
  }
  slot.tex_coord = tex_coord;
  const tinygltf::Texture& texture = model_.textures[size_t(texture_index)];
  const int image = texture_source(texture);
  if (image < 0 || static_cast<size_t>(image) >= model_.images.size()) {
    warn(what, describe("texture", size_t(texture_index), texture.name) + " has " +
                   (image < 0 ? std::string("no image source")
                              : "image " + std::to_string(image) + ", out of range (the file has " +
                                    std::to_string(model_.images.size()) + " images)") +
                   "; the factor is used instead");
    return slot;
  }
  slot.sampling = sampling(texture.sampler, what);
  if (!(texture_transform.Type() == tinygltf::NULL_TYPE)) read_texture_transform(texture_transform, slot, what);
  const auto key = std::make_pair(size_t(image), encoding);
  auto [found, inserted] = by_image_.try_emplace(key, int(requests_.size()));
  if (inserted) requests_.push_back({size_t(image), encoding, {}});
  requests_[size_t(found->second)].users.push_back(what);
  slot.texture = found->second;
  return slot;
}

std::string TextureTable::over_limits(const ImageHeader& header, size_t copies) const {
  const std::string size = std::to_string(header.width) + "x" + std::to_string(header.height);
  if (header.width <= 0 || header.height <= 0) return {};  // the decoder gives the better message
  if (header.pixels() > limits_.max_pixels) {
    return "its declared size " + size + " is over the limit of " + std::to_string(limits_.max_pixels) +
           " pixels per texture";
  }
  const uint64_t bytes = uint64_t(header.pixels()) * sizeof(float) * 4 * copies;
  if (bytes > limits_.max_total_bytes || decoded_bytes_ > limits_.max_total_bytes - bytes) {
    constexpr uint64_t kMiB = uint64_t(1) << 20;
    return "its declared size " + size + " (" + std::to_string((bytes + kMiB - 1) / kMiB) +
           " MiB decoded) is more than is left of the scene's decoded-texture budget of " +
           std::to_string(limits_.max_total_bytes / kMiB) + " MiB (" + std::to_string(decoded_bytes_ / kMiB) +
           " MiB used by the textures before it)";
  }
  return {};
}

bool TextureTable::image_bytes(size_t image_index, const unsigned char*& data, size_t& size, std::string& name,
                               std::string& problem) {
  const tinygltf::Image& image = model_.images[image_index];
  name = image.uri.empty() ? "image" + std::to_string(image_index) + extension_for(image.mimeType) : image.uri;
  if (image.bufferView >= 0) {
    try {
      const auto [bytes, length] = buffer_view_bytes(model_, image.bufferView, "the image's bytes");
      data = bytes;
      size = length;
    } catch (const SceneError& e) {
      problem = e.what();
      return false;
    }
  } else if (!image.image.empty()) {
    data = image.image.data();
    size = image.image.size();
  } else if (!image.uri.empty()) {
    problem = "cannot read the file '" + image.uri + "' (missing or empty; looked for beside the glTF file)";
    return false;
  } else {
    problem = "the image has no data";
    return false;
  }
  if (size == 0) {
    problem = "the image has no data (0 bytes)";
    return false;
  }
  return true;
}

std::vector<ImageRGBA> TextureTable::decode(std::vector<Material>& materials) {
  // Requests of the same image, so that each image is decoded once however many slots use it.
  std::map<size_t, std::vector<size_t>> by_image;
  for (size_t r = 0; r < requests_.size(); ++r) by_image[requests_[r].image].push_back(r);

  std::vector<ImageRGBA> decoded(requests_.size());
  std::vector<char> ok(requests_.size(), 0);
  for (const auto& [image_index, requests] : by_image) {
    const unsigned char* data = nullptr;
    size_t size = 0;
    std::string name, problem;
    ImageRGBA pixels;
    if (image_bytes(image_index, data, size, name, problem)) {
      try {
        // The header first: a damaged or hostile file may declare gigapixels, which must never be allocated.
        problem = over_limits(read_image_header_from_memory(data, size, name), requests.size());
        if (problem.empty()) pixels = read_image_from_memory(data, size, name);
      } catch (const ImageError& e) {
        problem = std::string("cannot be decoded: ") + e.what();
      } catch (const std::exception& e) {
        // e.g. std::bad_alloc for damaged dimensions: still only this texture's problem.
        problem = std::string("cannot be decoded: ") + e.what();
      }
    }
    if (!problem.empty()) {
      std::vector<std::string> users;
      for (size_t r : requests) users.insert(users.end(), requests_[r].users.begin(), requests_[r].users.end());
      // Each user says what it does without the texture: a normal map leaves the mesh's own normals, every
      // other texture its material's factor.
      std::vector<std::string> fallbacks;
      for (const std::string& user : users) {
        const char* instead = user.ends_with("normalTexture") ? "the mesh's own normals" : "its factor";
        fallbacks.push_back(user + " uses " + instead);
      }
      warn(describe("image", image_index, model_.images[image_index].name),
           problem + "; instead, " + join(fallbacks));
      continue;
    }
    decoded_bytes_ += uint64_t(pixels.pixels.size()) * sizeof(float) * requests.size();
    for (size_t i = 0; i < requests.size(); ++i) {
      const size_t r = requests[i];
      // One copy per encoding; the last user takes the decoded pixels themselves.
      decoded[r] = i + 1 == requests.size() ? std::move(pixels) : pixels;
      if (requests_[r].encoding == TexelEncoding::srgb) convert_srgb_to_linear(decoded[r]);
      ok[r] = 1;
    }
  }

  std::vector<int> final_index(requests_.size(), -1);
  std::vector<ImageRGBA> textures;
  for (size_t r = 0; r < requests_.size(); ++r) {
    if (!ok[r]) continue;
    final_index[r] = int(textures.size());
    textures.push_back(std::move(decoded[r]));
  }
  for (Material& m : materials) {
    for (TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                              &m.emissive_texture, &m.transmission_texture}) {
      if (slot->present()) slot->texture = final_index[size_t(slot->texture)];
    }
  }
  return textures;
}

}  // namespace dacrt::gltf
