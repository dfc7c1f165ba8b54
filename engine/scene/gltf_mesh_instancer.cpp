#include "scene/gltf_mesh_instancer.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "scene/gltf_accessor_reader.h"
#include "scene/vertex_normals.h"

namespace dacrt::gltf {
namespace {

/// body(v) for every v in [0, n), in parallel for large meshes. Each vertex writes only its own outputs, so the
/// result is the same for any thread count.
template <typename Body>
void parallel_over(size_t n, const Body& body) {
  constexpr size_t kGrain = 2048;  // below this, scheduling costs more than it saves
  if (n < 2 * kGrain) {
    for (size_t v = 0; v < n; ++v) body(v);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v != r.end(); ++v) body(v);
  });
}

}  // namespace

MeshInstancer::MeshInstancer(const tinygltf::Model& model, const std::string& source, Attributes attributes,
                             MissingNormals missing_normals)
    : model_(model), source_(source), attributes_(attributes), missing_normals_(missing_normals),
      cache_(model.meshes.size()) {
  // Every primitive gets every set the file has (zeros where it lacks one), so that all vertices of the scene
  // have the same attributes.
  for (const tinygltf::Mesh& mesh : model.meshes) {
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      for (const auto& [name, accessor] : primitive.attributes) {
        if (name == "COLOR_0") has_colors_ = true;
        if (name == "TANGENT") has_tangents_ = true;
        if (!model.skins.empty() && name.rfind("JOINTS_", 0) == 0 && name.size() == 8 && std::isdigit(name[7])) {
          skin_sets_ = std::max(skin_sets_, size_t(name[7] - '0') + 1);
        }
        if (name.rfind("TEXCOORD_", 0) != 0) continue;
        const std::string digits = name.substr(9);
        if (digits.empty() || digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        uv_sets_ = std::max(uv_sets_, size_t(std::stoi(digits)) + 1);
      }
    }
  }
}

void MeshInstancer::add_instance(size_t mesh_index, const Mat4d& world, const std::vector<Mat4d>* joint_matrices,
                                 const std::vector<float>* morph_weights) {
  const LocalMesh& local = local_mesh(mesh_index);
  if (local.indices.empty()) return;
  if (mesh_.triangle_count() + local.indices.size() / 3 > kMaxTriangles) {
    std::ostringstream msg;
    msg << source_ << ": more than " << kMaxTriangles << " triangles after instancing meshes in nodes";
    throw SceneError(msg.str());
  }
  // A skinned mesh is placed by its joints alone: the specification ignores the skinned node's own transform.
  std::optional<std::vector<Mat4d>> skinned;
  if (joint_matrices && !local.weights.empty()) skinned = vertex_skin_matrices(local, *joint_matrices, mesh_index);
  // Morph targets first, in the mesh's space (then skinning or the node's transform applies to the result).
  // Copies only for a mesh with targets; every other instance reads the cached local mesh as it is.
  std::vector<Vec3f> morphed_positions, morphed_normals;
  const size_t targets = local.target_positions.size();
  if (targets > 0) {
    morphed_positions = local.positions;
    morphed_normals = local.normals;
    std::vector<float> weights(targets, 0.f);
    const std::vector<double>& defaults = model_.meshes[mesh_index].weights;
    for (size_t k = 0; k < targets && k < defaults.size(); ++k) weights[k] = float(defaults[k]);
    if (morph_weights) {
      if (morph_weights->size() != targets) {
        throw SceneError(source_ + ": " + describe("mesh", mesh_index, model_.meshes[mesh_index].name) + " has " +
                         std::to_string(targets) + " morph targets but is given " +
                         std::to_string(morph_weights->size()) + " weights");
      }
      weights = *morph_weights;
    }
    parallel_over(morphed_positions.size(), [&](size_t v) {
      for (size_t k = 0; k < targets; ++k) {
        if (weights[k] == 0.f) continue;
        morphed_positions[v] = morphed_positions[v] + local.target_positions[k][v] * weights[k];
        if (!local.target_normals[k].empty()) morphed_normals[v] = morphed_normals[v] + local.target_normals[k][v] * weights[k];
      }
    });
  }
  std::vector<Vec3f> positions(local.positions.size());
  parallel_over(positions.size(), [&](size_t v) {
    positions[v] = (skinned ? (*skinned)[v] : world).point(targets > 0 ? morphed_positions[v] : local.positions[v]);
  });
  // A mirroring node transform reverses the winding (glTF 2.0 specification, "Transformations"); swap two
  // corners back so that front faces stay counter-clockwise in world space. (Skins are left as they are: their
  // matrices mirror per vertex, which no exporter does.)
  std::vector<uint32_t> indices = local.indices;
  if (!skinned && world.determinant3() < 0.0) {
    for (size_t i = 0; i < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
  }
  if (attributes_ == Attributes::shading) {
    add_shading(local, targets > 0 ? morphed_normals : local.normals, world, skinned ? &*skinned : nullptr, positions,
                indices);
  }
  const auto base = static_cast<uint32_t>(mesh_.positions.size());
  mesh_.positions.insert(mesh_.positions.end(), positions.begin(), positions.end());
  mesh_.indices.reserve(mesh_.indices.size() + indices.size());
  for (uint32_t index : indices) mesh_.indices.push_back(base + index);
}

std::vector<Mat4d> MeshInstancer::vertex_skin_matrices(const LocalMesh& local, const std::vector<Mat4d>& joints,
                                                       size_t mesh_index) {
  const size_t count = local.positions.size();
  const size_t influences = local.weights.size() / count;
  std::vector<Mat4d> out(count);
  std::vector<double> sums(count);
  std::vector<char> names_missing_joint(count, 0);
  // Per vertex and independent, so in parallel (a frame of a 60k-triangle figure blends ~35k matrices); the
  // checks are read back in vertex order below, so the messages do not depend on the thread count.
  parallel_over(count, [&](size_t v) {
    const uint32_t* j = &local.joints[influences * v];
    const float* w = &local.weights[influences * v];
    double sum = 0;
    for (size_t i = 0; i < influences; ++i) sum += w[i];
    sums[v] = sum;
    if (!(sum > 0.0) || !std::isfinite(sum)) return;
    Mat4d& m = out[v];
    for (auto& row : m.m) std::fill(std::begin(row), std::end(row), 0.0);
    for (size_t i = 0; i < influences; ++i) {
      if (w[i] == 0.f) continue;  // an unused slot may name any joint
      if (j[i] >= joints.size()) {
        names_missing_joint[v] = 1;
        return;
      }
      const double weight = w[i] / sum;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m.m[r][c] += weight * joints[j[i]].m[r][c];
    }
  });
  size_t off = 0;      // vertices whose weights' sum is more than 1% from one
  double worst = 1.0;  // the sum farthest from one
  for (size_t v = 0; v < count; ++v) {
    const double sum = sums[v];
    // glTF 2.0 "Skinned Mesh Attributes": the weights of a vertex sum to one. Quantized weights only nearly do,
    // and some published models (Khronos' CesiumMan: sums down to 0.69) not at all: every sum is renormalised,
    // with a warning when one is off by more than 1%. A vertex bound to no joint at all is refused.
    if (!(sum > 0.0) || !std::isfinite(sum)) {
      std::ostringstream msg;
      msg << source_ << ": " << describe("mesh", mesh_index, model_.meshes[mesh_index].name) << ": vertex " << v
          << "'s WEIGHTS sum to " << sum << ", not 1 (it is bound to no joint)";
      throw SceneError(msg.str());
    }
    if (names_missing_joint[v]) {
      const uint32_t* j = &local.joints[influences * v];
      const float* w = &local.weights[influences * v];
      uint32_t joint = 0;
      for (size_t i = 0; i < influences; ++i)
        if (w[i] != 0.f && j[i] >= joints.size()) joint = j[i];
      std::ostringstream msg;
      msg << source_ << ": " << describe("mesh", mesh_index, model_.meshes[mesh_index].name) << ": a vertex names joint "
          << joint << " of a skin with " << joints.size() << " joints";
      throw SceneError(msg.str());
    }
    if (std::fabs(sum - 1.0) > 0.01) {
      ++off;
      if (std::fabs(sum - 1.0) > std::fabs(worst - 1.0)) worst = sum;
    }
  }
  if (off > 0) {
    std::ostringstream msg;
    msg << source_ << ": " << describe("mesh", mesh_index, model_.meshes[mesh_index].name) << ": the WEIGHTS of " << off
        << " vertices do not sum to 1 (one sums to " << worst << "); they are renormalised";
    shading_.warnings.push_back(msg.str());
  }
  return out;
}

namespace {

/// How a normal transforms under M: by the inverse transpose of its linear part, M^-T = C / det(M) with C the
/// cofactor matrix; C * sign(det) has the same direction and stays defined for a singular M (a node that
/// flattens its mesh onto a plane still gives that plane's normal).
struct NormalTransform {
  double cofactor[3][3];
  double sign;
  explicit NormalTransform(const Mat4d& world) {
    const auto& m = world.m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        cofactor[i][j] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];
      }
    sign = world.determinant3() < 0.0 ? -1.0 : 1.0;
  }
  /// The unit transformed normal, or false when it vanishes.
  bool apply(const Vec3f& n, Vec3f& out) const {
    double t[3];
    for (int i = 0; i < 3; ++i) t[i] = sign * (cofactor[i][0] * n.x + cofactor[i][1] * n.y + cofactor[i][2] * n.z);
    const double scale = std::fmax(std::fabs(t[0]), std::fmax(std::fabs(t[1]), std::fabs(t[2])));
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    for (double& c : t) c /= scale;
    const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    out = {float(t[0] / len), float(t[1] / len), float(t[2] / len)};
    return true;
  }
};

}  // namespace

void MeshInstancer::add_shading(const LocalMesh& local, const std::vector<Vec3f>& local_normals, const Mat4d& world,
                                const std::vector<Mat4d>* skinned, const std::vector<Vec3f>& world_positions,
                                const std::vector<uint32_t>& world_indices) {
  const NormalTransform node_transform(world);
  const size_t count = local.positions.size();
  std::vector<Vec3f> normals(count);
  std::vector<char> needs_computing(count, 0);  // no usable normal from the file
  parallel_over(count, [&](size_t v) {
    if (local.has_normal[v] == flat) return;  // zero: SurfaceShader falls back to the geometric normal
    // Skinned normals by the inverse transpose of the vertex's blended joint matrix.
    needs_computing[v] = local.has_normal[v] == computed_normal ||
                         !(skinned ? NormalTransform((*skinned)[v]).apply(local_normals[v], normals[v])
                                   : node_transform.apply(local_normals[v], normals[v]));
  });
  std::vector<size_t> computed;
  for (size_t v = 0; v < count; ++v)
    if (needs_computing[v]) computed.push_back(v);
  if (!computed.empty()) {
    // Computed from the world-space triangles, so that a non-uniform scale weights the faces by their real
    // areas; the winding is already the world one, so these agree with the geometric normals.
    FaceNormalSums sums(count);
    sums.add_triangles(world_positions, world_indices, 0, world_indices.size() / 3);
    for (size_t v : computed) normals[v] = sums.unit(v, {0.f, 0.f, 1.f});
  }
  shading_.normals.insert(shading_.normals.end(), normals.begin(), normals.end());
  shading_.uvs.insert(shading_.uvs.end(), local.uvs.begin(), local.uvs.end());
  shading_.extra_uvs.resize(local.extra_uvs.size());
  for (size_t k = 0; k < local.extra_uvs.size(); ++k) {
    shading_.extra_uvs[k].insert(shading_.extra_uvs[k].end(), local.extra_uvs[k].begin(), local.extra_uvs[k].end());
  }
  shading_.colors.insert(shading_.colors.end(), local.colors.begin(), local.colors.end());
  add_tangents(local, world, skinned);
  shading_.triangle_material.insert(shading_.triangle_material.end(), local.triangle_material.begin(),
                                    local.triangle_material.end());
}

void MeshInstancer::add_tangents(const LocalMesh& local, const Mat4d& world, const std::vector<Mat4d>* skinned) {
  if (!has_tangents_) return;
  // Tangents are directions in the surface: they transform by the linear part itself (glTF 2.0,
  // "Transformations"; skinned ones by the vertex's blended joint matrix). A mirroring matrix flips the frame's
  // handedness, which w carries: cross(M n, M t) = det(M) M^-T cross(n, t), so the bitangent cross(n, t) w
  // keeps its world direction with w sign(det).
  const float node_sign = world.determinant3() < 0.0 ? -1.f : 1.f;
  const size_t first = shading_.tangents.size();
  shading_.tangents.resize(first + 4 * local.positions.size());
  parallel_over(local.positions.size(), [&](size_t v) {
    const auto& m = (skinned ? (*skinned)[v] : world).m;
    const float sign = skinned ? ((*skinned)[v].determinant3() < 0.0 ? -1.f : 1.f) : node_sign;
    const float* t = &local.tangents[4 * v];
    double w[3];
    for (int i = 0; i < 3; ++i) w[i] = m[i][0] * t[0] + m[i][1] * t[1] + m[i][2] * t[2];
    const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    // Absent (all zero), non-finite, flattened by the node or without a handedness: no tangent, so the
    // renderer falls back to the frame of the UVs.
    const bool usable = len > 0.0 && std::isfinite(len) && std::isfinite(t[3]) && t[3] != 0.f;
    float* out = &shading_.tangents[first + 4 * v];
    for (int i = 0; i < 3; ++i) out[i] = usable ? float(w[i] / len) : 0.f;
    out[3] = usable ? (t[3] < 0.f ? -sign : sign) : 0.f;
  });
}

const MeshInstancer::LocalMesh& MeshInstancer::local_mesh(size_t mesh_index) {
  if (!cache_[mesh_index]) {
    LocalMesh local;
    // Primitives of one mesh often share one POSITION accessor (one vertex buffer, several index ranges): it
    // is read once.
    VertexRanges ranges;
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      add_primitive(local, ranges, mesh.primitives[p], mesh_index,
                    source_ + ": " + describe("mesh", mesh_index, mesh.name) + " primitive " + std::to_string(p));
    }
    keep_used_vertices(local);
    cache_[mesh_index] = std::move(local);
  }
  return *cache_[mesh_index];
}

/// Drops the vertices no triangle uses (those of skipped primitives, or the unused part of a shared accessor),
/// so that instancing copies only what can be hit; vertices are renumbered in order of first use.
void MeshInstancer::keep_used_vertices(LocalMesh& local) {
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> remap(local.positions.size(), kUnused);
  std::vector<uint32_t> order;  // old index of each kept vertex
  for (uint32_t& index : local.indices) {
    if (remap[index] == kUnused) {
      remap[index] = static_cast<uint32_t>(order.size());
      order.push_back(index);
    }
    index = remap[index];
  }
  auto gather = [&order](auto& values, size_t per_vertex) {
    if (values.empty()) return;
    std::remove_reference_t<decltype(values)> kept;
    kept.reserve(order.size() * per_vertex);
    for (uint32_t old : order)
      for (size_t k = 0; k < per_vertex; ++k) kept.push_back(values[per_vertex * old + k]);
    values = std::move(kept);
  };
  // Joints and weights come in sets of four per vertex, as many sets as the file has (JOINTS_0, JOINTS_1...).
  const size_t influences = local.positions.empty() ? 0 : local.weights.size() / local.positions.size();
  gather(local.positions, 1);
  gather(local.normals, 1);
  gather(local.has_normal, 1);
  gather(local.uvs, 2);
  for (std::vector<float>& set : local.extra_uvs) gather(set, 2);
  gather(local.colors, 4);
  gather(local.tangents, 4);
  for (std::vector<Vec3f>& t : local.target_positions) gather(t, 1);
  for (std::vector<Vec3f>& t : local.target_normals) gather(t, 1);
  if (influences > 0) {
    gather(local.joints, influences);
    gather(local.weights, influences);
  }
}

void MeshInstancer::add_primitive(LocalMesh& local, VertexRanges& ranges, const tinygltf::Primitive& primitive,
                                  size_t mesh_index, const std::string& what) {
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;  // absent mode means 4
  if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
      mode == TINYGLTF_MODE_LINE_STRIP) {
    return;  // not surfaces: nothing a ray can hit
  }
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    throw SceneError(what + ": unknown primitive mode " + std::to_string(mode));
  }
  const auto position = primitive.attributes.find("POSITION");
  // Without positions there is nothing to draw, and the specification asks clients to skip such primitives.
  if (position == primitive.attributes.end()) return;
  const bool shading = attributes_ == Attributes::shading;
  const int material = primitive.material < 0 ? -1 : primitive.material;
  if (shading && material >= 0 && static_cast<size_t>(material) >= model_.materials.size()) {
    std::ostringstream msg;
    msg << what << ": material " << material << " is out of range (the file has " << model_.materials.size()
        << " materials)";
    throw SceneError(msg.str());
  }
  VertexKey key{position->second, -1, -1, -1, -1, {}, {}};
  auto accessor_of = [&](const std::string& name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
  };
  for (size_t k = 0; k < skin_sets_; ++k) {
    key.skinning.push_back(accessor_of("JOINTS_" + std::to_string(k)));
    key.skinning.push_back(accessor_of("WEIGHTS_" + std::to_string(k)));
  }
  if (shading) {
    key.normal = accessor_of("NORMAL");
    key.tangent = accessor_of("TANGENT");
    key.color = accessor_of("COLOR_0");
    for (size_t k = 0; k < uv_sets_; ++k) key.texcoords.push_back(accessor_of("TEXCOORD_" + std::to_string(k)));
    key.material = material;
  }
  auto [range, inserted] = ranges.try_emplace(key, VertexRange{0, 0});
  if (inserted) {
    const std::vector<Vec3f> positions = read_positions(model_, position->second, what + ", POSITION");
    if (local.positions.size() + positions.size() >= std::numeric_limits<uint32_t>::max()) {
      throw SceneError(what + ": the mesh has more vertices than 32-bit indices can address");
    }
    range->second = {static_cast<uint32_t>(local.positions.size()), positions.size()};
    local.positions.insert(local.positions.end(), positions.begin(), positions.end());
    if (skin_sets_ > 0) read_skinning_attributes(local, primitive, positions.size(), what);
    read_morph_targets(local, primitive, positions.size(), mesh_index, what);
    if (shading) read_shading_attributes(local, primitive, positions.size(), what);
  }
  const VertexRange vertices = range->second;

  std::vector<uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = read_indices(model_, primitive.indices, what + ", indices");
  } else {
    indices.resize(vertices.count);
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<uint32_t>(i);
  }
  // Every vertex the primitive uses must exist and be finite; unused ones may hold anything.
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertices.count) {
      std::ostringstream msg;
      msg << what << ": index " << indices[i] << " (element " << i << " of accessor " << primitive.indices
          << ") is out of range for " << vertices.count << " vertices";
      throw SceneError(msg.str());
    }
    const Vec3f& p = local.positions[vertices.base + indices[i]];
    if (!is_finite(p)) {
      std::ostringstream msg;
      msg << what << ": vertex " << indices[i] << " of POSITION accessor " << position->second
          << " has a non-finite coordinate (" << p.x << ", " << p.y << ", " << p.z << ")";
      throw SceneError(msg.str());
    }
  }

  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
    local.indices.insert(local.indices.end(), {vertices.base + a, vertices.base + b, vertices.base + c});
    if (shading) local.triangle_material.push_back(material);
  };
  const size_t n = indices.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0) {
      throw SceneError(what + ": TRIANGLES with " + std::to_string(n) + " vertices, not a multiple of 3");
    }
    for (size_t i = 0; i < n; i += 3) emit(indices[i], indices[i + 1], indices[i + 2]);
    return;
  }
  // Strips and fans (glTF 2.0 specification, "Meshes": triangle i is {p_i, p_(i+1+i%2), p_(i+2-i%2)} for a
  // strip, {p_(i+1), p_(i+2), p_0} for a fan). Triangles with a repeated vertex only stitch strips together and
  // can never be hit, so they are dropped.
  for (size_t i = 0; i + 2 < n; ++i) {
    uint32_t a, b, c;
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      a = indices[i], b = indices[i + 1 + i % 2], c = indices[i + 2 - i % 2];
    } else {
      a = indices[i + 1], b = indices[i + 2], c = indices[0];
    }
    if (a != b && b != c && a != c) emit(a, b, c);
  }
}

void MeshInstancer::read_morph_targets(LocalMesh& local, const tinygltf::Primitive& primitive, size_t vertex_count,
                                       size_t mesh_index, const std::string& what) {
  // Every primitive of a mesh has the same number of targets (glTF 2.0 "Morph Targets"); a mesh whose first
  // primitive has none has none.
  const size_t targets = local.target_positions.size();
  const size_t before = local.positions.size() - vertex_count;  // this primitive's vertices start here
  if (before == 0 && targets == 0 && !primitive.targets.empty()) {
    local.target_positions.resize(primitive.targets.size());
    local.target_normals.resize(primitive.targets.size());
  } else if (primitive.targets.size() != local.target_positions.size()) {
    throw SceneError(what + ": " + std::to_string(primitive.targets.size()) + " morph targets, but the mesh's first " +
                     "primitive has " + std::to_string(local.target_positions.size()) + " (" +
                     describe("mesh", mesh_index, model_.meshes[mesh_index].name) + ")");
  }
  for (size_t k = 0; k < local.target_positions.size(); ++k) {
    const std::map<std::string, int>& target = primitive.targets[k];
    std::vector<Vec3f> positions(vertex_count), normals;
    if (const auto found = target.find("POSITION"); found != target.end()) {
      positions = read_positions(model_, found->second, what + ", target " + std::to_string(k) + " POSITION");
    }
    if (const auto found = target.find("NORMAL"); found != target.end() && attributes_ == Attributes::shading) {
      normals = read_normals(model_, found->second, what + ", target " + std::to_string(k) + " NORMAL");
    }
    if (positions.size() != vertex_count || (!normals.empty() && normals.size() != vertex_count)) {
      throw SceneError(what + ": morph target " + std::to_string(k) + " has " + std::to_string(positions.size()) +
                       " elements but POSITION has " + std::to_string(vertex_count));
    }
    for (const Vec3f& d : positions) {
      if (!is_finite(d)) throw SceneError(what + ": morph target " + std::to_string(k) + " has a non-finite displacement");
    }
    local.target_positions[k].insert(local.target_positions[k].end(), positions.begin(), positions.end());
    if (attributes_ == Attributes::shading) {
      normals.resize(vertex_count, Vec3f{});
      local.target_normals[k].insert(local.target_normals[k].end(), normals.begin(), normals.end());
    }
  }
}

void MeshInstancer::read_skinning_attributes(LocalMesh& local, const tinygltf::Primitive& primitive,
                                             size_t vertex_count, const std::string& what) {
  // Vertices of primitives without a set get zero weights there (and a vertex with no weights at all is
  // refused when it is skinned: its weights do not sum to one).
  const size_t base = local.joints.size();
  local.joints.resize(base + 4 * skin_sets_ * vertex_count, 0);
  local.weights.resize(base + 4 * skin_sets_ * vertex_count, 0.f);
  for (size_t k = 0; k < skin_sets_; ++k) {
    const auto joints = primitive.attributes.find("JOINTS_" + std::to_string(k));
    const auto weights = primitive.attributes.find("WEIGHTS_" + std::to_string(k));
    if ((joints == primitive.attributes.end()) != (weights == primitive.attributes.end())) {
      throw SceneError(what + ": JOINTS_" + std::to_string(k) + " and WEIGHTS_" + std::to_string(k) +
                       " must come together");
    }
    if (joints == primitive.attributes.end()) continue;
    const std::vector<uint32_t> j = read_joints(model_, joints->second, what + ", JOINTS_" + std::to_string(k));
    const std::vector<float> w = read_weights(model_, weights->second, what + ", WEIGHTS_" + std::to_string(k));
    if (j.size() != 4 * vertex_count || w.size() != 4 * vertex_count) {
      throw SceneError(what + ": JOINTS_" + std::to_string(k) + " / WEIGHTS_" + std::to_string(k) + " have " +
                       std::to_string(j.size() / 4) + " / " + std::to_string(w.size() / 4) +
                       " elements but POSITION has " + std::to_string(vertex_count));
    }
    for (size_t v = 0; v < vertex_count; ++v)
      for (size_t c = 0; c < 4; ++c) {
        if (!std::isfinite(w[4 * v + c]) || w[4 * v + c] < 0.f) {
          throw SceneError(what + ": WEIGHTS_" + std::to_string(k) + " of vertex " + std::to_string(v) +
                           " is negative or not finite");
        }
        local.joints[base + 4 * skin_sets_ * v + 4 * k + c] = j[4 * v + c];
        local.weights[base + 4 * skin_sets_ * v + 4 * k + c] = w[4 * v + c];
      }
  }
}

void MeshInstancer::read_shading_attributes(LocalMesh& local, const tinygltf::Primitive& primitive,
                                            size_t vertex_count, const std::string& what) {
  // Every attribute of a primitive has POSITION's count (glTF 2.0 specification, "Meshes").
  auto read_attribute = [&](const char* name, size_t per_element, auto reader) {
    const auto attribute = primitive.attributes.find(name);
    using Values = decltype(reader(0, std::string()));
    if (attribute == primitive.attributes.end()) return std::optional<Values>();
    Values values = reader(attribute->second, what + ", " + name);
    const size_t count = values.size() / per_element;
    if (count != vertex_count) {
      std::ostringstream msg;
      msg << what << ": " << name << " accessor " << attribute->second << " has " << count
          << " elements but POSITION has " << vertex_count;
      throw SceneError(msg.str());
    }
    return std::optional<Values>(std::move(values));
  };

  const std::optional<std::vector<Vec3f>> normals =
      read_attribute("NORMAL", 1, [&](int a, const std::string& w) { return read_normals(model_, a, w); });
  size_t unusable = 0;
  for (size_t v = 0; v < vertex_count; ++v) {
    const Vec3f n = normals ? (*normals)[v] : Vec3f{};
    const bool usable = normals && is_finite(n) && max_abs_component(n) > 0.f;
    unusable += normals && !usable;
    local.normals.push_back(n);
    if (usable) {
      local.has_normal.push_back(from_file);
    } else {
      local.has_normal.push_back(!normals && missing_normals_ == MissingNormals::flat ? flat : computed_normal);
    }
  }
  if (unusable > 0) {
    shading_.warnings.push_back(what + ": " + std::to_string(unusable) +
                                " NORMAL values are zero or not finite; normals computed from the triangles "
                                "replace them");
  }

  local.extra_uvs.resize(uv_sets_ - 1);
  for (size_t k = 0; k < uv_sets_; ++k) {
    const std::string name = "TEXCOORD_" + std::to_string(k);
    const std::optional<std::vector<float>> uvs =
        read_attribute(name.c_str(), 2, [&](int a, const std::string& w) { return read_texcoords(model_, a, w); });
    std::vector<float>& out = k == 0 ? local.uvs : local.extra_uvs[k - 1];
    size_t non_finite = 0;
    for (size_t i = 0; i < 2 * vertex_count; ++i) {
      const float uv = uvs ? (*uvs)[i] : 0.f;
      non_finite += !std::isfinite(uv);
      out.push_back(std::isfinite(uv) ? uv : 0.f);
    }
    if (non_finite > 0) {
      shading_.warnings.push_back(what + ": " + std::to_string(non_finite) + " " + name +
                                  " values are not finite; 0 replaces them");
    }
  }

  if (has_tangents_) {
    const std::optional<std::vector<float>> tangents =
        read_attribute("TANGENT", 4, [&](int a, const std::string& w) { return read_tangents(model_, a, w); });
    if (tangents) {
      local.tangents.insert(local.tangents.end(), tangents->begin(), tangents->end());
    } else {
      local.tangents.resize(local.tangents.size() + 4 * vertex_count, 0.f);
    }
  }

  if (!has_colors_) return;
  const std::optional<std::vector<float>> colors =
      read_attribute("COLOR_0", 4, [&](int a, const std::string& w) { return read_colors(model_, a, w); });
  size_t repaired = 0;
  for (size_t i = 0; i < 4 * vertex_count; ++i) {
    const float c = colors ? (*colors)[i] : 1.f;
    // Float colours outside [0, 1] would add energy; the glTF schema bounds them to [0, 1] ("Meshes").
    const float kept = c >= 0.f ? (c <= 1.f ? c : 1.f) : 0.f;
    repaired += kept != c;
    local.colors.push_back(kept);
  }
  if (repaired > 0) {
    shading_.warnings.push_back(what + ": " + std::to_string(repaired) +
                                " COLOR_0 values are outside [0, 1] or not finite; they are clamped");
  }
}

}  // namespace dacrt::gltf
