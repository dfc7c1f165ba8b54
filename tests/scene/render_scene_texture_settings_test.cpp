// load_render_scene's texture settings and vertex attributes beyond TEXCOORD_0: samplers (wrap modes and
// filters), KHR_texture_transform, texCoord sets, COLOR_0 in every allowed encoding, KHR_materials_unlit and
// doubleSided, from small glTF files written here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "render_scene_test_support.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using nlohmann::json;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
namespace st = scene_testing;
using namespace render_scene_testing;

/// triangle_with_material with a 2x1 embedded texture as base colour, the texture's sampler set to `sampler`
/// (omitted when null) and the textureInfo's extensions to `info_extensions` (omitted when null).
RenderScene load_textured(const json& sampler, const json& info_extensions = nullptr, int tex_coord = -1) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int texture = add_embedded_png(w, make_png(2, 1, kTexels));
  json info = {{"index", texture}};
  if (!info_extensions.is_null()) info["extensions"] = info_extensions;
  if (tex_coord >= 0) info["texCoord"] = tex_coord;
  w.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = info;
  if (!sampler.is_null()) {
    w.doc["samplers"].push_back(sampler);
    w.doc["textures"][size_t(texture)]["sampler"] = 0;
  }
  return load_render_scene(w.write_embedded(dir, "textured.gltf"));
}

TEST(RenderSceneTextureSettings, ReadsTheSamplersWrapModesAndFilters) {
  const RenderScene s = load_textured({{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9729}});
  const TextureSampling& t = s.materials[0].base_color_texture.sampling;
  EXPECT_EQ(t.wrap_s, TextureWrap::clamp_to_edge);
  EXPECT_EQ(t.wrap_t, TextureWrap::mirrored_repeat);
  EXPECT_EQ(t.mag, TextureFilter::nearest);
  EXPECT_EQ(t.min, TextureFilter::linear);
  EXPECT_FALSE(t.mipmaps);
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);

  const TextureSampling m = load_textured({{"minFilter", 9984}}).materials[0].base_color_texture.sampling;
  EXPECT_EQ(m.min, TextureFilter::nearest);  // NEAREST_MIPMAP_NEAREST
  EXPECT_TRUE(m.mipmaps);
  EXPECT_EQ(m.between_levels, TextureFilter::nearest);
  const TextureSampling l = load_textured({{"minFilter", 9986}}).materials[0].base_color_texture.sampling;
  EXPECT_EQ(l.min, TextureFilter::nearest);  // NEAREST_MIPMAP_LINEAR
  EXPECT_EQ(l.between_levels, TextureFilter::linear);
}

TEST(RenderSceneTextureSettings, UndefinedSamplersRepeatAndFilterTrilinearly) {
  for (const json& sampler : {json(nullptr), json::object()}) {
    const TextureSampling t = load_textured(sampler).materials[0].base_color_texture.sampling;
    EXPECT_EQ(t.wrap_s, TextureWrap::repeat);
    EXPECT_EQ(t.wrap_t, TextureWrap::repeat);
    EXPECT_EQ(t.mag, TextureFilter::linear);
    EXPECT_EQ(t.min, TextureFilter::linear);
    EXPECT_TRUE(t.mipmaps);
    EXPECT_EQ(t.between_levels, TextureFilter::linear);
  }
}

TEST(RenderSceneTextureSettings, UnknownSamplerValuesAreWarningsNamingTheSampler) {
  const RenderScene s = load_textured({{"wrapS", 1234}, {"magFilter", 9987}});
  EXPECT_EQ(s.materials[0].base_color_texture.sampling.wrap_s, TextureWrap::repeat);
  EXPECT_EQ(s.materials[0].base_color_texture.sampling.mag, TextureFilter::linear);
  EXPECT_TRUE(any_warning_contains(s, "wrapS 1234")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "magFilter 9987")) << all_warnings(s);
}

TEST(RenderSceneTextureSettings, ReadsKhrTextureTransformAsAMatrix) {
  const RenderScene s = load_textured(
      nullptr, {{"KHR_texture_transform", {{"offset", {0.5, -0.25}}, {"rotation", 0.5}, {"scale", {2.0, 3.0}}}}});
  const UvTransform& t = s.materials[0].base_color_texture.transform;
  const float c = std::cos(0.5f), sn = std::sin(0.5f);
  const float expected[6] = {2.f * c, 3.f * sn, 0.5f, -2.f * sn, 3.f * c, -0.25f};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(t.m[k], expected[k], 1e-6f) << k;
  EXPECT_FALSE(any_warning_contains(s, "KHR_texture_transform")) << all_warnings(s);
  EXPECT_TRUE(load_textured(nullptr).materials[0].base_color_texture.transform.is_identity());
}

TEST(RenderSceneTextureSettings, TextureTransformTexCoordOverridesTheTextureInfos) {
  const RenderScene s = load_textured(nullptr, {{"KHR_texture_transform", {{"texCoord", 1}}}}, 0);
  EXPECT_EQ(s.materials[0].base_color_texture.tex_coord, 1);
  // No primitive has TEXCOORD_1: a warning says the texture reads UV (0, 0).
  EXPECT_TRUE(any_warning_contains(s, "TEXCOORD_1, which no primitive has")) << all_warnings(s);
  EXPECT_TRUE(s.materials[0].base_color_texture.present());
}

TEST(RenderSceneTextureSettings, ABadTextureTransformIsAWarningAndTheDefaultIsUsed) {
  const RenderScene s = load_textured(nullptr, {{"KHR_texture_transform", {{"scale", {1.0}}, {"rotation", "x"}}}});
  EXPECT_TRUE(s.materials[0].base_color_texture.transform.is_identity());
  EXPECT_TRUE(any_warning_contains(s, "KHR_texture_transform.scale")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "KHR_texture_transform.rotation")) << all_warnings(s);
}

TEST(RenderSceneTextureSettings, LoadsEveryTexCoordSetAPrimitiveHas) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const std::vector<float> uv1 = {0.f, 0.f, 1.f, 0.f, 0.f, 1.f};
  const std::vector<float> uv2 = {0.5f, 0.5f, 0.25f, 0.75f, 0.125f, 1.f};
  w.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] =
      w.add_accessor(w.add_view(uv1.data(), uv1.size() * 4), st::kFloat, 3, "VEC2");
  w.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_2"] =
      w.add_accessor(w.add_view(uv2.data(), uv2.size() * 4), st::kFloat, 3, "VEC2");
  const int texture = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0]["emissiveTexture"] = {{"index", texture}, {"texCoord", 2}};
  w.doc["materials"][0]["emissiveFactor"] = {1.0, 1.0, 1.0};
  const RenderScene s = load_render_scene(w.write_embedded(dir, "multi_uv.gltf"));
  EXPECT_EQ(s.materials[0].emissive_texture.tex_coord, 2);
  ASSERT_EQ(s.extra_uvs.size(), 2u);
  ASSERT_EQ(s.extra_uvs[1].size(), 6u);
  // The triangle's vertices in file order (one primitive, all vertices used once).
  EXPECT_EQ(s.extra_uvs[0], uv1);
  EXPECT_EQ(s.extra_uvs[1], uv2);
  EXPECT_FALSE(any_warning_contains(s, "TEXCOORD")) << all_warnings(s);
}

/// triangle_with_material plus a COLOR_0 accessor of `type` with `component_type` holding `bytes`.
RenderScene load_colored(const std::string& type, int component_type, const void* bytes, size_t size,
                         bool normalized) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int accessor = w.add_accessor(w.add_view(bytes, size), component_type, 3, type);
  if (normalized) w.doc["accessors"][size_t(accessor)]["normalized"] = true;
  w.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = accessor;
  return load_render_scene(w.write_embedded(dir, "colors.gltf"));
}

TEST(RenderSceneVertexColors, DecodesFloatVec3WithAlphaOne) {
  const std::vector<float> c = {1.f, 0.f, 0.f, 0.f, 0.5f, 0.f, 0.f, 0.f, 0.25f};
  const RenderScene s = load_colored("VEC3", st::kFloat, c.data(), c.size() * 4, false);
  const std::vector<float> expected = {1.f, 0.f, 0.f, 1.f, 0.f, 0.5f, 0.f, 1.f, 0.f, 0.f, 0.25f, 1.f};
  EXPECT_EQ(s.colors, expected);
}

TEST(RenderSceneVertexColors, DecodesNormalizedUnsignedBytesAndShorts) {
  const std::vector<uint8_t> bytes = {255, 0, 51, 255, 0, 255, 0, 128, 0, 0, 255, 0};
  const RenderScene b = load_colored("VEC4", st::kUnsignedByte, bytes.data(), bytes.size(), true);
  ASSERT_EQ(b.colors.size(), 12u);
  EXPECT_FLOAT_EQ(b.colors[2], 51.f / 255.f);  // c / 255
  EXPECT_FLOAT_EQ(b.colors[7], 128.f / 255.f);
  EXPECT_FLOAT_EQ(b.colors[11], 0.f);
  const std::vector<uint16_t> shorts = {65535, 0, 13107, 0, 32768, 65535, 0, 0, 1, 2, 3, 4};
  const RenderScene s = load_colored("VEC4", st::kUnsignedShort, shorts.data(), shorts.size() * 2, true);
  ASSERT_EQ(s.colors.size(), 12u);
  EXPECT_FLOAT_EQ(s.colors[0], 1.f);
  EXPECT_FLOAT_EQ(s.colors[2], 0.2f);  // 13107 / 65535
  EXPECT_FLOAT_EQ(s.colors[4], 32768.f / 65535.f);
  EXPECT_FLOAT_EQ(s.colors[11], 4.f / 65535.f);
}

TEST(RenderSceneVertexColors, RefusesIntegersThatAreNotNormalized) {
  const std::vector<uint8_t> bytes(12, 1);
  const std::string error = scene_error([&] { load_colored("VEC4", st::kUnsignedByte, bytes.data(), 12, false); });
  EXPECT_NE(error.find("COLOR components must be FLOAT or normalized"), std::string::npos) << error;
}

TEST(RenderSceneVertexColors, PrimitivesWithoutColor0AreWhiteAndFilesWithoutAnyHaveNone) {
  TempDir dir;
  EXPECT_TRUE(load_render_scene(triangle_with_material(json::object()).write_embedded(dir, "plain.gltf")).colors.empty());
  // Two primitives, one coloured: the other's vertices read (1, 1, 1, 1).
  GltfWriter w = triangle_with_material(json::object());
  json plain = w.doc["meshes"][0]["primitives"][0];
  const std::vector<float> c(9, 0.5f);
  w.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
      w.add_accessor(w.add_view(c.data(), c.size() * 4), st::kFloat, 3, "VEC3");
  w.doc["meshes"][0]["primitives"].push_back(plain);
  const RenderScene s = load_render_scene(w.write_embedded(dir, "mixed.gltf"));
  ASSERT_EQ(s.colors.size(), 4 * s.mesh.positions.size());
  ASSERT_EQ(s.mesh.positions.size(), 6u);
  for (size_t k = 0; k < 12; ++k) EXPECT_FLOAT_EQ(s.colors[k], k % 4 == 3 ? 1.f : 0.5f) << k;
  for (size_t k = 12; k < 24; ++k) EXPECT_FLOAT_EQ(s.colors[k], 1.f) << k;
}

TEST(RenderSceneMaterials, ReadsKhrMaterialsUnlitAndDoubleSidedAndCullsBackFaces) {
  TempDir dir;
  GltfWriter w = triangle_with_material({{"extensions", {{"KHR_materials_unlit", json::object()}}}});
  w.doc["extensionsUsed"] = {"KHR_materials_unlit"};
  w.doc["extensionsRequired"] = {"KHR_materials_unlit"};
  const RenderScene s = load_render_scene(w.write_embedded(dir, "unlit.gltf"));
  EXPECT_TRUE(s.materials[0].unlit);
  EXPECT_FALSE(s.materials[0].double_sided);
  EXPECT_TRUE(s.cull_back_faces);
  EXPECT_TRUE(s.culls_back_of(s.materials[0]));
  EXPECT_FALSE(any_warning_contains(s, "KHR_materials_unlit")) << all_warnings(s);
  Material transmissive = s.materials[0];
  transmissive.transmission = 0.5f;
  EXPECT_FALSE(s.culls_back_of(transmissive));  // refracted rays leave through the back faces
  transmissive.transmission = 0.f;
  transmissive.double_sided = true;
  EXPECT_FALSE(s.culls_back_of(transmissive));
}

}  // namespace
}  // namespace dacrt
