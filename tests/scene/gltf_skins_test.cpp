// Skins in load_render_scene: each vertex moves by the weighted sum of its joints' world x inverse-bind
// matrices, its normal by that sum's inverse transpose; the skinned node's own transform is ignored; bad
// skins are refused naming what is wrong. On the Khronos skinned figures (../shared/scenes/animated/), chosen
// vertices at several animation times against an evaluation of the glTF formula written here.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <filesystem>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "render_scene_test_support.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_scene_testing;  // json, GltfWriter, TempDir, st:: (scene_test_support.h)

/// The unit triangle skinned to two joint nodes: joint 0 at the origin, joint 1 translated by (0, 2, 0) (or
/// as `joint1` says). Vertex 0 follows joint 0, vertex 1 joint 1, vertex 2 half each. The mesh node itself is
/// translated by (10, 0, 0), which skinning must ignore.
struct SkinnedFile {
  GltfWriter w = triangle_with_material(json::object());
  std::vector<uint8_t> joints = {0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
  std::vector<float> weights = {1, 0, 0, 0, 0, 1, 0, 0, 0.5f, 0.5f, 0, 0};
  json joint1 = {{"translation", {0.0, 2.0, 0.0}}};
  std::vector<int> skin_joints = {1, 2};
  int node_skin = 0;
  std::vector<float> inverse_bind;  ///< column-major MAT4s; none: identities
  RenderScene load() {
    const std::vector<Vec3f> normals(3, Vec3f{0, 0, 1});
    json& primitive = w.doc["meshes"][0]["primitives"][0];
    primitive["attributes"]["NORMAL"] = w.add_accessor(w.add_view(normals.data(), 36), st::kFloat, 3, "VEC3");
    primitive["attributes"]["JOINTS_0"] =
        w.add_accessor(w.add_view(joints.data(), joints.size()), st::kUnsignedByte, joints.size() / 4, "VEC4");
    primitive["attributes"]["WEIGHTS_0"] =
        w.add_accessor(w.add_view(weights.data(), weights.size() * 4), st::kFloat, weights.size() / 4, "VEC4");
    w.doc["nodes"][0]["translation"] = {10.0, 0.0, 0.0};
    w.doc["nodes"][0]["skin"] = node_skin;
    const int j0 = w.add_node(json::object());
    json n1 = joint1;
    const int j1 = w.add_node(n1);
    (void)j0, (void)j1;
    json skin = {{"joints", skin_joints}};
    if (!inverse_bind.empty()) {
      skin["inverseBindMatrices"] =
          w.add_accessor(w.add_view(inverse_bind.data(), inverse_bind.size() * 4), st::kFloat, inverse_bind.size() / 16, "MAT4");
    }
    w.doc["skins"].push_back(skin);
    TempDir dir;
    return load_render_scene(w.write_embedded(dir, "skinned.gltf"));
  }
};

TEST(GltfSkins, VerticesMoveByTheirWeightedJointsAndTheMeshNodeIsIgnored) {
  SkinnedFile f;
  const RenderScene s = f.load();
  ASSERT_EQ(s.mesh.triangle_count(), 1u);
  st::expect_near(s.mesh.vertex(0, 0), {0, 0, 0});
  st::expect_near(s.mesh.vertex(0, 1), {1, 2, 0});
  st::expect_near(s.mesh.vertex(0, 2), {0, 2, 0});  // (0, 1, 0) moved by half of (0, 2, 0)
  EXPECT_FALSE(any_warning_contains(s, "skin")) << all_warnings(s);
}

TEST(GltfSkins, NormalsTurnWithTheBlendedJointMatrix) {
  SkinnedFile f;
  // Joint 1 turned 90 degrees about x: +z normals of its vertices become -y... blended halfway for vertex 2.
  f.joint1 = {{"rotation", {0.7071068, 0.0, 0.0, 0.7071068}}};
  const RenderScene s = f.load();
  ASSERT_EQ(s.normals.size(), 3u);
  // The loader keeps the file's vertex order for one primitive.
  st::expect_near(s.normals[0], {0, 0, 1});
  st::expect_near(s.normals[1], {0, -1, 0});
  const float h = std::sqrt(0.5f);
  st::expect_near(s.normals[2], {0, -h, h});  // the inverse transpose of (I + R) / 2, renormalised
}

TEST(GltfSkins, WeightsAreRenormalisedWithAWarningOrRefusedWhenThereAreNone) {
  SkinnedFile f;
  f.weights = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0.25f, 0.25f, 0, 0};  // every sum 0.5
  const RenderScene s = f.load();
  st::expect_near(s.mesh.vertex(0, 1), {1, 2, 0});
  EXPECT_TRUE(any_warning_contains(s, "the WEIGHTS of 3 vertices do not sum to 1 (one sums to 0.5)")) << all_warnings(s);
  SkinnedFile g;
  g.weights[4] = g.weights[5] = 0.f;
  const std::string e = scene_error([&] { g.load(); });
  EXPECT_NE(e.find("vertex 1's WEIGHTS sum to 0, not 1 (it is bound to no joint)"), std::string::npos) << e;
}

TEST(GltfSkins, BadSkinsAreRefusedNamingWhatIsWrong) {
  {
    SkinnedFile f;
    f.joints[5] = 5;
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("a vertex names joint 5 of a skin with 2 joints"), std::string::npos) << e;
  }
  {
    SkinnedFile f;
    f.skin_joints = {1, 9};
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("skin 0 has joint node 9, out of range (the file has 3 nodes)"), std::string::npos) << e;
  }
  {
    SkinnedFile f;
    f.node_skin = 4;
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("uses skin 4, out of range (the file has 1 skins)"), std::string::npos) << e;
  }
  {
    SkinnedFile f;
    f.inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("1 inverse bind matrices for 2 joints"), std::string::npos) << e;
  }
  {
    // An inverse bind matrix that moves joint 1's vertices back by its own translation: the bind pose.
    SkinnedFile f;
    f.inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1};
    const RenderScene s = f.load();
    st::expect_near(s.mesh.vertex(0, 1), {1, 0, 0});
  }
  {
    SkinnedFile f;
    f.w.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_1"] = 0;  // no WEIGHTS_1
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("JOINTS_1 and WEIGHTS_1 must come together"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace dacrt

#include "scene/gltf_animation.h"
#include "scene/gltf_model_file.h"

namespace dacrt {
namespace {

// ---- The glTF skinning formula evaluated here, apart from the loader: world matrices by walking parents,
// ---- accessors read by hand (the sample models' float positions and weights, 16-bit joints).

using Matrix = std::array<std::array<double, 4>, 4>;

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Matrix node_local(const tinygltf::Node& n, const std::optional<gltf::Mat4d>& animated) {
  Matrix m{};
  if (animated) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = animated->m[i][j];
    return m;
  }
  if (!n.matrix.empty()) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = n.matrix[size_t(j) * 4 + size_t(i)];
    return m;
  }
  const double x = n.rotation.empty() ? 0 : n.rotation[0], y = n.rotation.empty() ? 0 : n.rotation[1];
  const double z = n.rotation.empty() ? 0 : n.rotation[2], w = n.rotation.empty() ? 1 : n.rotation[3];
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j] * (n.scale.empty() ? 1.0 : n.scale[size_t(j)]);
    m[i][3] = n.translation.empty() ? 0.0 : n.translation[size_t(i)];
  }
  m[3][3] = 1;
  return m;
}

const unsigned char* element(const tinygltf::Model& model, int accessor, size_t i, size_t size) {
  const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
  const size_t stride = v.byteStride ? v.byteStride : size;
  return model.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset + i * stride;
}

void expect_skinned_vertices_match_the_formula(const std::string& model_name, size_t samples) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/animated/" + model_name + "/" + model_name + ".gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (no shared scenes)";
  const tinygltf::Model model = gltf::read_gltf_model(path, gltf::ImageBytes::keep_encoded);
  const std::vector<gltf::Animation> animations = gltf::read_animations(model, path);
  ASSERT_FALSE(animations.empty());
  std::vector<long> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int c : model.nodes[n].children) parent[size_t(c)] = long(n);
  for (const double t : {animations[0].start, 0.5 * (animations[0].start + animations[0].end), animations[0].end}) {
    RenderSceneOptions options;
    options.animation_time = t;
    const RenderScene scene = load_render_scene(path, options);
    const auto locals = gltf::animated_local_transforms(model, animations[0], t);
    std::vector<Matrix> world(model.nodes.size());
    std::vector<char> done(model.nodes.size(), 0);
    const std::function<const Matrix&(size_t)> world_of = [&](size_t n) -> const Matrix& {
      if (!done[n]) {
        const Matrix local = node_local(model.nodes[n], locals[n]);
        world[n] = parent[n] < 0 ? local : multiply(world_of(size_t(parent[n])), local);
        done[n] = 1;
      }
      return world[n];
    };
    const BBox3f bounds = scene.mesh.bounds();
    const float tolerance = 1e-4f * length(bounds.hi - bounds.lo);
    size_t checked = 0;
    for (const tinygltf::Node& node : model.nodes) {
      if (node.skin < 0 || node.mesh < 0) continue;
      const tinygltf::Skin& skin = model.skins[size_t(node.skin)];
      for (const tinygltf::Primitive& p : model.meshes[size_t(node.mesh)].primitives) {
        const int pos = p.attributes.at("POSITION"), joints = p.attributes.at("JOINTS_0"),
                  weights = p.attributes.at("WEIGHTS_0");
        ASSERT_EQ(model.accessors[size_t(joints)].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        const size_t count = model.accessors[size_t(pos)].count;
        for (size_t k = 0; k < samples; ++k) {
          const size_t v = (k * 7919u) % count;
          float x[3], w[4];
          uint16_t j[4];
          std::memcpy(x, element(model, pos, v, 12), 12);
          std::memcpy(w, element(model, weights, v, 16), 16);
          std::memcpy(j, element(model, joints, v, 8), 8);
          const double sum = double(w[0]) + w[1] + w[2] + w[3];
          double want[3] = {0, 0, 0};
          for (int i = 0; i < 4; ++i) {
            if (w[i] == 0.f) continue;
            Matrix inverse_bind{};
            float ibm[16];
            std::memcpy(ibm, element(model, skin.inverseBindMatrices, j[i], 64), 64);
            for (int r = 0; r < 4; ++r)
              for (int c = 0; c < 4; ++c) inverse_bind[r][c] = ibm[c * 4 + r];
            const Matrix m = multiply(world_of(size_t(skin.joints[j[i]])), inverse_bind);
            for (int r = 0; r < 3; ++r) want[r] += w[i] / sum * (m[r][0] * x[0] + m[r][1] * x[1] + m[r][2] * x[2] + m[r][3]);
          }
          const Vec3f expected{float(want[0]), float(want[1]), float(want[2])};
          float nearest = 1e30f;
          for (const Vec3f& q : scene.mesh.positions) nearest = std::min(nearest, length(q - expected));
          ASSERT_LT(nearest, tolerance) << model_name << " at t = " << t << ": vertex " << v << " should be at ("
                                        << expected.x << ", " << expected.y << ", " << expected.z << ")";
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 0u);
    for (const Vec3f& n : scene.normals) {
      if (n.x != 0.f || n.y != 0.f || n.z != 0.f) {
        ASSERT_NEAR(length(n), 1.f, 1e-5f) << "skinned normals stay unit";
      }
    }
  }
}

TEST(GltfSkins, BrainStemVerticesFollowTheFormulaThroughItsWalk) { expect_skinned_vertices_match_the_formula("BrainStem", 6); }

TEST(GltfSkins, CesiumManVerticesFollowTheFormulaThroughItsWalk) { expect_skinned_vertices_match_the_formula("CesiumMan", 40); }

}  // namespace
}  // namespace dacrt
