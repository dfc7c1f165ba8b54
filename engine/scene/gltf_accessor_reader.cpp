#include "scene/gltf_accessor_reader.h"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "scene/triangle_mesh.h"

namespace dacrt::gltf {
namespace {

// An accessor without a bufferView is all zeros (glTF 2.0 specification, "Accessors") and costs memory without any data in the
// file to bound it, so its count is capped; 64M elements is far above any real use of the feature.
constexpr size_t kMaxZeroFilledElements = size_t{1} << 26;

size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* component_type_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

[[noreturn]] void fail(const std::string& what, const std::string& problem) { throw SceneError(what + ": " + problem); }

/// The bufferView `view_index`, checked: in range, its buffer in range, and its bytes inside that buffer.
const tinygltf::BufferView& checked_view(const tinygltf::Model& model, int view_index, const std::string& what) {
  if (view_index < 0 || static_cast<size_t>(view_index) >= model.bufferViews.size()) {
    std::ostringstream msg;
    msg << "bufferView " << view_index << " is out of range (the file has " << model.bufferViews.size()
        << " bufferViews)";
    fail(what, msg.str());
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(view_index)];
  const std::string view_what = what + ", bufferView " + std::to_string(view_index);
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    std::ostringstream msg;
    msg << "buffer " << view.buffer << " is out of range (the file has " << model.buffers.size() << " buffers)";
    fail(view_what, msg.str());
  }
  const size_t buffer_size = model.buffers[static_cast<size_t>(view.buffer)].data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
    std::ostringstream msg;
    msg << "bytes [" << view.byteOffset << ", " << view.byteOffset << " + " << view.byteLength
        << ") run past the end of buffer " << view.buffer << " (" << buffer_size << " bytes)";
    fail(view_what, msg.str());
  }
  return view;
}

/// Checks that `count` elements of `element_size` bytes, `stride` bytes apart, starting `offset` bytes into
/// buffer view `view_index`, lie inside the view and the view inside its buffer. Returns the first element.
/// All comparisons are arranged so that no size_t product or sum can wrap.
const unsigned char* locate(const tinygltf::Model& model, int view_index, size_t offset, size_t count,
                            size_t element_size, size_t stride, const std::string& what) {
  const tinygltf::BufferView& view = checked_view(model, view_index, what);
  const std::string view_what = what + ", bufferView " + std::to_string(view_index);
  if (count == 0) return nullptr;
  // The last element ends at offset + (count - 1) stride + element_size, which must not pass byteLength.
  const size_t length = view.byteLength;
  if (offset > length || element_size > length - offset || (count - 1) > (length - offset - element_size) / stride) {
    std::ostringstream msg;
    msg << count << " elements of " << element_size << " bytes with stride " << stride << " from byte offset "
        << offset << " run past the end of the bufferView (" << length << " bytes)";
    fail(view_what, msg.str());
  }
  return model.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset + offset;
}

/// Where an accessor's bytes are, with every range already checked: the dense elements (none when the accessor
/// has no bufferView) and the sparse substitutions.
struct AccessorLayout {
  const unsigned char* dense = nullptr;
  size_t dense_count = 0, stride = 0, element_size = 0;
  const unsigned char* sparse_indices = nullptr;
  const unsigned char* sparse_values = nullptr;
  size_t sparse_count = 0, sparse_index_size = 0;
};

/// The element that sparse entry k replaces.
uint32_t sparse_index(const AccessorLayout& layout, size_t k) {
  const unsigned char* p = layout.sparse_indices + k * layout.sparse_index_size;
  if (layout.sparse_index_size == 1) return *p;
  if (layout.sparse_index_size == 2) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

/// Checks every byte range the accessor reads, before anything is allocated for its elements.
AccessorLayout layout_of(const tinygltf::Model& model, const tinygltf::Accessor& accessor, size_t element_size,
                         const std::string& what) {
  AccessorLayout layout;
  layout.element_size = element_size;
  if (accessor.bufferView >= 0) {
    const auto& views = model.bufferViews;
    layout.stride = element_size;
    if (static_cast<size_t>(accessor.bufferView) < views.size() &&
        views[static_cast<size_t>(accessor.bufferView)].byteStride != 0) {
      layout.stride = views[static_cast<size_t>(accessor.bufferView)].byteStride;
      if (layout.stride < element_size) {
        std::ostringstream msg;
        msg << "byteStride " << layout.stride << " of bufferView " << accessor.bufferView
            << " is smaller than the " << element_size << "-byte element";
        fail(what, msg.str());
      }
    }
    layout.dense =
        locate(model, accessor.bufferView, accessor.byteOffset, accessor.count, element_size, layout.stride, what);
    layout.dense_count = accessor.count;
  }
  if (!accessor.sparse.isSparse) return layout;

  const auto& sparse = accessor.sparse;
  const std::string sparse_what = what + ", sparse";
  if (sparse.count < 0 || static_cast<size_t>(sparse.count) > accessor.count) {
    std::ostringstream msg;
    msg << "count " << sparse.count << " is not in [0, " << accessor.count << "]";
    fail(sparse_what, msg.str());
  }
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail(sparse_what, "negative byteOffset");
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    fail(sparse_what, std::string("indices have component type ") + component_type_name(index_type) +
                          ", not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  layout.sparse_index_size = component_size(index_type);
  layout.sparse_count = static_cast<size_t>(sparse.count);
  // Sparse indices and values are tightly packed whatever their bufferViews' byteStride says (glTF 2.0
  // specification, "Sparse Accessors").
  layout.sparse_indices = locate(model, sparse.indices.bufferView, size_t(sparse.indices.byteOffset),
                                 layout.sparse_count, layout.sparse_index_size, layout.sparse_index_size,
                                 sparse_what + " indices");
  layout.sparse_values = locate(model, sparse.values.bufferView, size_t(sparse.values.byteOffset),
                                layout.sparse_count, element_size, element_size, sparse_what + " values");
  for (size_t k = 0; k < layout.sparse_count; ++k) {
    const uint32_t target = sparse_index(layout, k);
    if (target >= accessor.count) {
      std::ostringstream msg;
      msg << "index " << target << " (entry " << k << ") is out of range for " << accessor.count << " elements";
      fail(sparse_what, msg.str());
    }
  }
  return layout;
}

/// Calls store(element_index, bytes) for every element the accessor defines: the dense elements (none without
/// a bufferView: the caller's zero-initialised output stands), then the sparse substitutions, which override
/// them (glTF 2.0 specification, "Sparse Accessors").
template <typename Store>
void for_each_element(const AccessorLayout& layout, Store&& store) {
  for (size_t i = 0; i < layout.dense_count; ++i) store(i, layout.dense + i * layout.stride);
  for (size_t k = 0; k < layout.sparse_count; ++k) {
    store(sparse_index(layout, k), layout.sparse_values + k * layout.element_size);
  }
}

/// Validates what every accessor read needs and returns "where: accessor N ('name')" for its messages.
std::string check_accessor(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model.accessors.size()) {
    std::ostringstream msg;
    msg << where << ": accessor " << accessor_index << " is out of range (the file has " << model.accessors.size()
        << " accessors)";
    throw SceneError(msg.str());
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  std::string what = where + ": accessor " + std::to_string(accessor_index);
  if (!accessor.name.empty()) what += " ('" + accessor.name + "')";
  if (accessor.bufferView < 0 && accessor.count > kMaxZeroFilledElements) {
    std::ostringstream msg;
    msg << "has no bufferView but a count of " << accessor.count << " (at most " << kMaxZeroFilledElements
        << " zero elements are accepted)";
    fail(what, msg.str());
  }
  return what;
}

float decode_component(const unsigned char* p, int component_type, bool normalized) {
  // Normalized integers map to [0, 1] (unsigned, c / (2^n - 1)) or [-1, 1] (signed, max(c / (2^(n-1) - 1), -1)),
  // the glTF 2.0 specification's rule for normalized accessors, which KHR_mesh_quantization extends to POSITION.
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<int8_t>(*p);
      return normalized ? std::max(float(v) / 127.f, -1.f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.f, -1.f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.f : float(v);
    }
    default: return 0.f;  // unreachable: the readers refuse other types first
  }
}

/// The checked layout of an accessor of `components`-vectors (SCALAR, VEC2, VEC3, VEC4; 16: MAT4 FLOAT) whose component type the caller
/// has checked. Called before anything is allocated for the elements, so a huge count fails here first.
AccessorLayout vector_layout(const tinygltf::Model& model, const tinygltf::Accessor& accessor, int components,
                             const char* attribute, const std::string& what) {
  const int expected_type = components == 1   ? TINYGLTF_TYPE_SCALAR
                            : components == 2 ? TINYGLTF_TYPE_VEC2
                            : components == 3 ? TINYGLTF_TYPE_VEC3
                            : components == 4 ? TINYGLTF_TYPE_VEC4
                                              : TINYGLTF_TYPE_MAT4;
  if (accessor.type != expected_type) {
    fail(what, std::string(attribute) + " must be " + type_name(expected_type) + ", not " + type_name(accessor.type));
  }
  return layout_of(model, accessor, size_t(components) * component_size(accessor.componentType), what);
}

/// Calls store(element_index, values) with every element of the layout decoded to float.
template <typename Store>
void decode_vectors(const AccessorLayout& layout, const tinygltf::Accessor& accessor, int components, Store&& store) {
  const int type = accessor.componentType;
  const size_t size = component_size(type);
  const bool normalized = accessor.normalized;
  for_each_element(layout, [&](size_t i, const unsigned char* p) {
    float v[16] = {};
    for (int c = 0; c < components; ++c) v[c] = decode_component(p + size_t(c) * size, type, normalized);
    store(i, v);
  });
}

}  // namespace

std::vector<Vec3f> read_positions(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const std::string what = check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && type != TINYGLTF_COMPONENT_TYPE_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    if (accessor.type != TINYGLTF_TYPE_VEC3) {
      fail(what, std::string("POSITION must be VEC3, not ") + type_name(accessor.type));
    }
    fail(what, std::string("POSITION components must be FLOAT (or a KHR_mesh_quantization 8- or 16-bit "
                           "integer), not ") + component_type_name(type));
  }
  const AccessorLayout layout = vector_layout(model, accessor, 3, "POSITION", what);
  std::vector<Vec3f> positions(accessor.count);
  decode_vectors(layout, accessor, 3, [&](size_t i, const float* v) { positions[i] = {v[0], v[1], v[2]}; });
  return positions;
}

namespace {

/// `components` floats per element of an accessor whose component type `accepts` (else an error: `attribute`
/// "components must be " `allowed`), decoded as stored (normalized integers scaled, nothing renormalised).
template <typename Accepts>
std::vector<float> read_float_elements(const tinygltf::Model& model, int accessor_index, const std::string& where,
                                       int components, const char* attribute, Accepts accepts,
                                       const std::string& allowed) {
  const std::string what = check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && !accepts(type, accessor.normalized)) {
    fail(what, std::string(attribute) + " components must be " + allowed + ", not " +
                   (accessor.normalized ? "normalized " : "") + component_type_name(type));
  }
  const AccessorLayout layout = vector_layout(model, accessor, components, attribute, what);
  const auto n = size_t(components);
  std::vector<float> values(n * accessor.count, 0.f);
  decode_vectors(layout, accessor, components, [&](size_t i, const float* v) {
    for (size_t c = 0; c < n; ++c) values[n * i + c] = v[c];
  });
  return values;
}

/// NORMAL (VEC3) or TANGENT (VEC4): FLOAT in core glTF, or the normalized BYTE and SHORT of
/// KHR_mesh_quantization.
std::vector<float> read_directions(const tinygltf::Model& model, int accessor_index, const std::string& where,
                                   int components, const char* attribute) {
  const auto quantized = [](int type, bool normalized) {
    return normalized && (type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_SHORT);
  };
  return read_float_elements(model, accessor_index, where, components, attribute, quantized,
                             "FLOAT (or KHR_mesh_quantization's normalized BYTE or SHORT)");
}

}  // namespace

std::vector<float> read_animation_values(const tinygltf::Model& model, int accessor_index, const std::string& where,
                                         int components, bool normalized_integers, const char* what_values) {
  const auto integer = [normalized_integers](int type, bool normalized) {
    return normalized_integers && normalized &&
           (type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
            type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  };
  return read_float_elements(model, accessor_index, where, components, what_values, integer,
                             normalized_integers ? "FLOAT or a normalized 8- or 16-bit integer" : "FLOAT");
}

std::vector<uint32_t> read_joints(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || accessor.normalized) {
    fail(check_accessor(model, accessor_index, where),
         std::string("JOINTS components must be UNSIGNED_BYTE or UNSIGNED_SHORT, not ") +
             (accessor.normalized ? "normalized " : "") + component_type_name(accessor.componentType));
  }
  const auto unsigned_integer = [](int type, bool normalized) {
    return !normalized && (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  };
  const std::vector<float> values =
      read_float_elements(model, accessor_index, where, 4, "JOINTS", unsigned_integer, "UNSIGNED_BYTE or UNSIGNED_SHORT");
  return std::vector<uint32_t>(values.begin(), values.end());  // integers below 2^16: exact in float
}

std::vector<float> read_weights(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const auto normalized_unsigned = [](int type, bool normalized) {
    return normalized && (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  };
  return read_float_elements(model, accessor_index, where, 4, "WEIGHTS", normalized_unsigned,
                             "FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
}

std::vector<Vec3f> read_normals(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const std::vector<float> values = read_directions(model, accessor_index, where, 3, "NORMAL");
  std::vector<Vec3f> normals(values.size() / 3);
  for (size_t i = 0; i < normals.size(); ++i) normals[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
  return normals;
}

std::vector<float> read_tangents(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  return read_directions(model, accessor_index, where, 4, "TANGENT");
}

std::vector<float> read_texcoords(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const std::string what = check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  const int type = accessor.componentType;
  // Core glTF: FLOAT, normalized UNSIGNED_BYTE or UNSIGNED_SHORT; KHR_mesh_quantization adds the signed and
  // the unnormalized 8- and 16-bit integers.
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && type != TINYGLTF_COMPONENT_TYPE_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    fail(what, std::string("TEXCOORD components must be FLOAT or an 8- or 16-bit integer, not ") +
                   component_type_name(type));
  }
  const AccessorLayout layout = vector_layout(model, accessor, 2, "TEXCOORD", what);
  std::vector<float> uvs(2 * accessor.count);
  decode_vectors(layout, accessor, 2, [&](size_t i, const float* v) {
    uvs[2 * i] = v[0];
    uvs[2 * i + 1] = v[1];
  });
  return uvs;
}

std::vector<float> read_colors(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const std::string what = check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  const int type = accessor.componentType;
  // glTF 2.0 "Meshes", attribute COLOR_n: VEC3 or VEC4 of FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT.
  const bool normalized_integer =
      (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
      accessor.normalized;
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized_integer) {
    fail(what, std::string("COLOR components must be FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT, not ") +
                   (accessor.normalized ? "normalized " : "") + component_type_name(type));
  }
  if (accessor.type != TINYGLTF_TYPE_VEC3 && accessor.type != TINYGLTF_TYPE_VEC4) {
    fail(what, std::string("COLOR must be VEC3 or VEC4, not ") + type_name(accessor.type));
  }
  const int components = accessor.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
  const AccessorLayout layout = vector_layout(model, accessor, components, "COLOR", what);
  std::vector<float> colors(4 * accessor.count, 0.f);
  // Elements the accessor leaves undefined (no bufferView) are zero, alpha included; VEC3 colours are opaque.
  if (components == 3) {
    for (size_t i = 0; i < accessor.count; ++i) colors[4 * i + 3] = 1.f;
  }
  decode_vectors(layout, accessor, components, [&](size_t i, const float* v) {
    for (int c = 0; c < components; ++c) colors[4 * i + size_t(c)] = v[c];
  });
  return colors;
}

std::pair<const unsigned char*, size_t> buffer_view_bytes(const tinygltf::Model& model, int view_index,
                                                          const std::string& what) {
  const tinygltf::BufferView& view = checked_view(model, view_index, what);
  return {model.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset, view.byteLength};
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor_index, const std::string& where) {
  const std::string what = check_accessor(model, accessor_index, where);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(accessor_index)];
  if (accessor.type != TINYGLTF_TYPE_SCALAR) {
    fail(what, std::string("indices must be SCALAR, not ") + type_name(accessor.type));
  }
  const int type = accessor.componentType;
  if (accessor.normalized) fail(what, "indices must not be normalized");
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    fail(what, std::string("indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not ") +
                   component_type_name(type));
  }
  const AccessorLayout layout = layout_of(model, accessor, component_size(type), what);
  std::vector<uint32_t> indices(accessor.count);
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      for_each_element(layout, [&](size_t i, const unsigned char* p) { indices[i] = *p; });
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      for_each_element(layout, [&](size_t i, const unsigned char* p) {
        uint16_t v;
        std::memcpy(&v, p, 2);
        indices[i] = v;
      });
      break;
    default:  // UNSIGNED_INT, checked above
      for_each_element(layout, [&](size_t i, const unsigned char* p) { std::memcpy(&indices[i], p, 4); });
      break;
  }
  return indices;
}

}  // namespace dacrt::gltf
