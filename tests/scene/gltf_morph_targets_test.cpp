// Morph targets in load_render_scene: POSITION and NORMAL displacements added times their weights, the
// weights from the animation at the time asked for, else the node's, else the mesh's defaults; mismatched
// target counts refused. AnimatedMorphCube (../shared/scenes/animated/) against the formula evaluated here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "render_scene_test_support.h"
#include "scene/gltf_animation.h"
#include "scene/gltf_model_file.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_scene_testing;  // json, GltfWriter, TempDir, st:: (scene_test_support.h)

/// The unit triangle with two targets: target 0 lifts every vertex by (0, 0, 1), target 1 moves vertex 1 by
/// (1, 0, 0) and tilts the normals toward +x.
struct MorphedFile {
  GltfWriter w = triangle_with_material(json::object());
  MorphedFile() {
    const std::vector<Vec3f> normals(3, Vec3f{0, 0, 1});
    const std::vector<Vec3f> lift(3, Vec3f{0, 0, 1}), move = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
    const std::vector<Vec3f> tilt(3, Vec3f{1, 0, 0});
    json& primitive = w.doc["meshes"][0]["primitives"][0];
    primitive["attributes"]["NORMAL"] = w.add_accessor(w.add_view(normals.data(), 36), st::kFloat, 3, "VEC3");
    primitive["targets"] = {{{"POSITION", w.add_positions(lift)}},
                            {{"POSITION", w.add_positions(move)},
                             {"NORMAL", w.add_accessor(w.add_view(tilt.data(), 36), st::kFloat, 3, "VEC3")}}};
    w.doc["meshes"][0]["weights"] = {0.5, 0.0};
  }
  RenderScene load(std::optional<double> time = std::nullopt) {
    TempDir dir;
    RenderSceneOptions options;
    options.animation_time = time;
    return load_render_scene(w.write_embedded(dir, "morphed.gltf"), options);
  }
};

TEST(GltfMorphTargets, TheMeshsDefaultWeightsApply) {
  const RenderScene s = MorphedFile().load();
  st::expect_near(s.mesh.vertex(0, 0), {0, 0, 0.5f});
  st::expect_near(s.mesh.vertex(0, 1), {1, 0, 0.5f});
  EXPECT_FALSE(any_warning_contains(s, "morph")) << all_warnings(s);
}

TEST(GltfMorphTargets, TheNodesWeightsOverrideAndNormalsMorphToo) {
  MorphedFile f;
  f.w.doc["nodes"][0]["weights"] = {0.0, 1.0};
  const RenderScene s = f.load();
  st::expect_near(s.mesh.vertex(0, 1), {2, 0, 0});
  const float h = std::sqrt(0.5f);
  st::expect_near(s.normals[0], {h, 0, h});  // (0, 0, 1) + (1, 0, 0), renormalised
}

TEST(GltfMorphTargets, AnimatedWeightsInterpolate) {
  MorphedFile f;
  const std::vector<float> times = {0.f, 2.f}, weights = {0.f, 0.f, 1.f, 1.f};  // key 0: (0, 0); key 1: (1, 1)
  const int input = f.w.add_accessor(f.w.add_view(times.data(), 8), st::kFloat, 2, "SCALAR");
  const int output = f.w.add_accessor(f.w.add_view(weights.data(), 16), st::kFloat, 4, "SCALAR");
  f.w.doc["animations"].push_back({{"samplers", {{{"input", input}, {"output", output}}}},
                                   {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
  const RenderScene s = f.load(0.5);  // weights (0.25, 0.25)
  st::expect_near(s.mesh.vertex(0, 1), {1.25f, 0, 0.25f});
  st::expect_near(f.load(std::nullopt).mesh.vertex(0, 1), {1, 0, 0.5f});  // no time: the mesh's defaults
}

TEST(GltfMorphTargets, MismatchedCountsAreRefused) {
  {
    MorphedFile f;
    f.w.doc["nodes"][0]["weights"] = {1.0};
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("has 2 morph targets but is given 1 weights"), std::string::npos) << e;
  }
  {
    MorphedFile f;
    json second = f.w.doc["meshes"][0]["primitives"][0];
    second["targets"].erase(1);
    second["attributes"]["TEXCOORD_0"] = f.w.add_accessor(-1, st::kFloat, 3, "VEC2");  // not merged with the first
    f.w.doc["meshes"][0]["primitives"].push_back(second);
    const std::string e = scene_error([&] { f.load(); });
    EXPECT_NE(e.find("1 morph targets, but the mesh's first primitive has 2"), std::string::npos) << e;
  }
}

// AnimatedMorphCube: one mesh, two targets, one weights animation.
TEST(GltfMorphTargets, AnimatedMorphCubeFollowsTheFormula) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/animated/AnimatedMorphCube/AnimatedMorphCube.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (no shared scenes)";
  const tinygltf::Model model = gltf::read_gltf_model(path, gltf::ImageBytes::keep_encoded);
  const std::vector<gltf::Animation> animations = gltf::read_animations(model, path);
  const tinygltf::Primitive& p = model.meshes[0].primitives[0];
  const auto read_vec3 = [&](int accessor) {
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
    std::vector<Vec3f> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
      const unsigned char* e = model.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset +
                               i * (v.byteStride ? v.byteStride : 12);
      std::memcpy(&out[i], e, 12);
    }
    return out;
  };
  const std::vector<Vec3f> base = read_vec3(p.attributes.at("POSITION"));
  const std::vector<Vec3f> t0 = read_vec3(p.targets[0].at("POSITION")), t1 = read_vec3(p.targets[1].at("POSITION"));
  const gltf::Animation& a = animations.at(0);
  for (const double t : {a.start, 0.3 * a.end, 0.6 * a.end, a.end}) {
    RenderSceneOptions options;
    options.animation_time = t;
    const RenderScene scene = load_render_scene(path, options);
    const std::vector<float> w = *gltf::animated_morph_weights(model, a, t).at(0);
    ASSERT_EQ(w.size(), 2u);
    // The morphed cube's extent along each axis, through the node's scale 100 and its half turn about
    // (0, 1, -1), which maps the local x, y, z axes to -x, -z, -y.
    const BBox3f bounds = scene.mesh.bounds();
    BBox3f want_local;
    for (size_t v = 0; v < base.size(); ++v) want_local.extend(base[v] + t0[v] * w[0] + t1[v] * w[1]);
    const Vec3f got = bounds.hi - bounds.lo, want = (want_local.hi - want_local.lo) * 100.f;
    EXPECT_NEAR(got.x, want.x, 1e-3f * want.x) << "t = " << t;
    EXPECT_NEAR(got.y, want.z, 1e-3f * want.z) << "t = " << t;
    EXPECT_NEAR(got.z, want.y, 1e-3f * want.y) << "t = " << t;
  }
}

}  // namespace
}  // namespace dacrt
