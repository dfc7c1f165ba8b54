// load_render_scene: materials and their textures read from small glTF files written here, damaged files, and
// the real bunny. Geometry (normals, uvs, triangles, errors) and lights/cameras have their own test files.

#include "scene/gltf_render_scene_loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "image/image_test_support.h"
#include "scene/procedural_random.h"
#include "render_scene_test_support.h"

namespace dacrt {
namespace {

using nlohmann::json;
using scene_testing::expect_near;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
using scene_testing::unit_triangle;
namespace st = scene_testing;
using namespace render_scene_testing;

// ---- Materials and textures

TEST(RenderSceneLoader, ReadsEveryMaterialField) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int texture = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0] = {
      {"name", "everything"},
      {"pbrMetallicRoughness",
       {{"baseColorFactor", {0.5, 0.25, 0.125, 0.75}},
        {"baseColorTexture", {{"index", texture}}},
        {"metallicFactor", 0.3},
        {"roughnessFactor", 0.6},
        {"metallicRoughnessTexture", {{"index", texture}}}}},
      {"normalTexture", {{"index", texture}, {"scale", 0.7}}},
      {"emissiveFactor", {0.1, 0.2, 0.3}},
      {"emissiveTexture", {{"index", texture}}},
      {"alphaMode", "MASK"},
      {"alphaCutoff", 0.35},
      {"doubleSided", true},
      {"extensions",
       {{"KHR_materials_emissive_strength", {{"emissiveStrength", 40.0}}},
        {"KHR_materials_transmission", {{"transmissionFactor", 0.9}, {"transmissionTexture", {{"index", texture}}}}},
        {"KHR_materials_ior", {{"ior", 1.33}}}}}};
  w.doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "KHR_materials_transmission", "KHR_materials_ior"};
  const RenderScene s = load_render_scene(w.write_glb(dir, "material.glb"));
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.materials.size(), 1u) << "every primitive has a material: no default appended";
  const Material& m = s.materials[0];
  EXPECT_EQ(m.name, "everything");
  EXPECT_FLOAT_EQ(m.base_color[0], 0.5f);
  EXPECT_FLOAT_EQ(m.base_color[1], 0.25f);
  EXPECT_FLOAT_EQ(m.base_color[2], 0.125f);
  EXPECT_FLOAT_EQ(m.base_color[3], 0.75f);
  EXPECT_FLOAT_EQ(m.metallic, 0.3f);
  EXPECT_FLOAT_EQ(m.roughness, 0.6f);
  EXPECT_FLOAT_EQ(m.normal_scale, 0.7f);
  EXPECT_FLOAT_EQ(m.emissive[0], 0.1f);
  EXPECT_FLOAT_EQ(m.emissive[1], 0.2f);
  EXPECT_FLOAT_EQ(m.emissive[2], 0.3f);
  EXPECT_FLOAT_EQ(m.emissive_strength, 40.f);
  EXPECT_EQ(m.alpha_mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.35f);
  EXPECT_TRUE(m.double_sided);
  EXPECT_FLOAT_EQ(m.transmission, 0.9f);
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_TRUE(m.is_emissive());
  // One image used as colour (base colour, emissive) and as data (the other three): two decoded copies.
  ASSERT_EQ(s.textures.size(), 2u);
  for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                  &m.emissive_texture, &m.transmission_texture}) {
    ASSERT_TRUE(slot->present());
  }
  EXPECT_EQ(m.base_color_texture.texture, m.emissive_texture.texture);
  EXPECT_EQ(m.metallic_roughness_texture.texture, m.normal_texture.texture);
  EXPECT_EQ(m.metallic_roughness_texture.texture, m.transmission_texture.texture);
  EXPECT_NE(m.base_color_texture.texture, m.normal_texture.texture);
  EXPECT_EQ(s.uvs, (std::vector<float>{0.25f, 0.5f, 0.75f, 0.5f, 0.25f, 0.5f}));
}

TEST(RenderSceneLoader, DefaultsFollowTheSpecificationAndABlendMaterial) {
  TempDir dir;
  GltfWriter w = triangle_with_material({{"alphaMode", "BLEND"}});
  const RenderScene s = load_render_scene(w.write_embedded(dir, "defaults.gltf"));
  const Material& m = s.materials.at(0);
  EXPECT_EQ(m.alpha_mode, AlphaMode::blend);
  EXPECT_EQ(m.base_color[0], 1.f);
  EXPECT_EQ(m.metallic, 1.f);
  EXPECT_EQ(m.roughness, 1.f);
  EXPECT_EQ(m.ior, 1.5f);
  EXPECT_EQ(m.transmission, 0.f);
  EXPECT_EQ(m.emissive_strength, 1.f);
  EXPECT_FALSE(m.is_emissive());
  EXPECT_FALSE(m.double_sided);
  EXPECT_FALSE(m.base_color_texture.present());
  EXPECT_TRUE(s.textures.empty());
}

TEST(RenderSceneLoader, DecodesEmbeddedPngsAndConvertsColourTexturesFromSrgb) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int texture = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0] = {{"pbrMetallicRoughness",
                            {{"baseColorTexture", {{"index", texture}}},
                             {"metallicRoughnessTexture", {{"index", texture}}}}}};
  const RenderScene s = load_render_scene(w.write_glb(dir, "textured.glb"));
  ASSERT_EQ(s.textures.size(), 2u) << all_warnings(s);
  const ImageRGBA& colour = s.textures.at(size_t(s.materials[0].base_color_texture.texture));
  const ImageRGBA& data = s.textures.at(size_t(s.materials[0].metallic_roughness_texture.texture));
  ASSERT_EQ(colour.width, 2);
  ASSERT_EQ(colour.height, 1);
  ASSERT_EQ(data.width, 2);
  for (int x = 0; x < 2; ++x) {
    for (int c = 0; c < 4; ++c) {
      const double stored = kTexels[size_t(4 * x + c)] / 255.0;
      SCOPED_TRACE("pixel " + std::to_string(x) + " channel " + std::to_string(c));
      EXPECT_NEAR(data.at(x, 0)[c], stored, 1e-6) << "data textures keep the stored values";
      // Alpha is linear in glTF; only RGB is sRGB-encoded.
      EXPECT_NEAR(colour.at(x, 0)[c], c == 3 ? stored : srgb_decode(stored), 1e-6);
    }
  }
  // A known value: sRGB 188/255 is linear 0.5029 (the 2.4 power branch); 10/255 is on the linear toe.
  EXPECT_NEAR(colour.at(0, 0)[0], 0.50289, 1e-4);
  EXPECT_NEAR(colour.at(0, 0)[1], 10.0 / 255.0 / 12.92, 1e-7);
}

TEST(RenderSceneLoader, Converts16BitColourTexturesFromSrgb) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  // One pixel (40000, 1000, 65535, 30000) / 65535, big-endian.
  const std::vector<uint16_t> samples = {40000, 1000, 65535, 30000};
  std::vector<uint8_t> bytes;
  for (uint16_t v : samples) bytes.insert(bytes.end(), {uint8_t(v >> 8), uint8_t(v)});
  const int texture = add_embedded_png(w, make_png(1, 1, bytes, 16));
  w.doc["materials"][0] = {{"emissiveTexture", {{"index", texture}}}};
  const RenderScene s = load_render_scene(w.write_glb(dir, "deep.glb"));
  ASSERT_TRUE(s.materials[0].emissive_texture.present()) << all_warnings(s);
  const float* texel = s.textures.at(size_t(s.materials[0].emissive_texture.texture)).at(0, 0);
  for (int c = 0; c < 4; ++c) {
    const double stored = samples[size_t(c)] / 65535.0;
    EXPECT_NEAR(texel[c], c == 3 ? stored : srgb_decode(stored), 1e-6) << c;
  }
}

TEST(RenderSceneLoader, DecodesDataUriAndExternalImageFiles) {
  TempDir dir;
  const std::vector<uint8_t> png = make_png(2, 1, kTexels);
  std::ofstream(dir.file("albedo.png"), std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                                                std::streamsize(png.size()));
  GltfWriter w = triangle_with_material(json::object());
  const int uri_texture = add_uri_image(w, "data:image/png;base64," + st::base64(png));
  const int file_texture = add_uri_image(w, "albedo.png");
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", file_texture}}}}},
                           {"normalTexture", {{"index", uri_texture}}}};
  const RenderScene s = load_render_scene(w.write_external(dir, "external.gltf", "external.bin"));
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.textures.size(), 2u);
  const Material& m = s.materials[0];
  ASSERT_TRUE(m.base_color_texture.present());
  ASSERT_TRUE(m.normal_texture.present());
  EXPECT_NEAR(s.textures[size_t(m.base_color_texture.texture)].at(1, 0)[1], srgb_decode(64 / 255.0), 1e-6);
  EXPECT_NEAR(s.textures[size_t(m.normal_texture.texture)].at(1, 0)[1], 64 / 255.0, 1e-6);
}

TEST(RenderSceneLoader, MissingOrBrokenTexturesAreWarningsAndFallBackToTheFactor) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int missing = add_uri_image(w, "no_such_texture.png");
  const std::vector<uint8_t> garbage = {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  const int broken = add_embedded_png(w, garbage);
  const int good = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0] = {{"pbrMetallicRoughness",
                            {{"baseColorFactor", {0.2, 0.4, 0.6, 1.0}},
                             {"baseColorTexture", {{"index", missing}}},
                             {"metallicRoughnessTexture", {{"index", broken}}}}},
                           {"emissiveTexture", {{"index", 99}}},
                           {"normalTexture", {{"index", good}}}};
  RenderScene s;
  ASSERT_NO_THROW(s = load_render_scene(w.write_embedded(dir, "broken.gltf")));
  const Material& m = s.materials.at(0);
  EXPECT_EQ(m.base_color_texture.texture, -1);
  EXPECT_EQ(m.metallic_roughness_texture.texture, -1);
  EXPECT_EQ(m.emissive_texture.texture, -1);
  EXPECT_FLOAT_EQ(m.base_color[1], 0.4f) << "the factor stays";
  // The good texture survives and is renumbered to the only decoded one.
  EXPECT_EQ(m.normal_texture.texture, 0);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 2);
  EXPECT_TRUE(any_warning_contains(s, "no_such_texture.png")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "image 1")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "texture 99 is out of range")) << all_warnings(s);
  EXPECT_EQ(s.warnings.size(), 3u) << all_warnings(s);
}

TEST(RenderSceneLoader, AMissingTextureWarningSaysWhatEachUserDoesInstead) {
  // One missing image used as a normal map and as a base colour: each use says, in a sentence of its own, what
  // it falls back to.
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int missing = add_uri_image(w, "missing_normal.png");
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", missing}}}}},
                           {"normalTexture", {{"index", missing}}}};
  RenderScene s;
  ASSERT_NO_THROW(s = load_render_scene(w.write_embedded(dir, "missing.gltf")));
  EXPECT_EQ(s.materials.at(0).normal_texture.texture, -1);
  EXPECT_TRUE(any_warning_contains(s, "normalTexture uses the mesh's own normals")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "baseColorTexture uses its factor")) << all_warnings(s);
  EXPECT_FALSE(any_warning_contains(s, "fall back")) << all_warnings(s);
}

TEST(RenderSceneLoader, ATextureDeclaringAHugeSizeIsAWarningNotAnAllocation) {
  // A damaged PNG whose header claims 100000 x 100000 pixels (160 GB as RGBA floats): the image reader refuses
  // the declared size before allocating anything, and the loader makes that a warning naming the image.
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int huge = add_embedded_png(w, image_testing::with_declared_size(make_png(2, 1, kTexels), 100000, 100000));
  const int good = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", huge}}}}},
                           {"normalTexture", {{"index", good}}}};
  RenderScene s;
  ASSERT_NO_THROW(s = load_render_scene(w.write_embedded(dir, "huge.gltf")));
  EXPECT_EQ(s.materials.at(0).base_color_texture.texture, -1);
  EXPECT_EQ(s.materials.at(0).normal_texture.texture, 0);
  ASSERT_EQ(s.textures.size(), 1u);
  ASSERT_EQ(s.warnings.size(), 1u) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "image 0")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "declared size 100000x100000")) << all_warnings(s);
}

TEST(RenderSceneLoader, TexturesOverTheCallersLimitsAreWarningsCheckedFromTheHeader) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  // Declares 4096 x 4096 (over the 2^20-pixel cap, far under the readers' 2^28) with 2 x 1 pixels of data.
  const int huge = add_embedded_png(w, image_testing::with_declared_size(make_png(2, 1, kTexels), 4096, 4096));
  const int first = add_embedded_png(w, make_png(2, 1, kTexels));
  std::vector<uint8_t> other_texels = kTexels;
  other_texels[0] = 7;
  const int second = add_embedded_png(w, make_png(2, 1, other_texels));
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", huge}}},
                                                     {"metallicRoughnessTexture", {{"index", first}}}}},
                           {"normalTexture", {{"index", second}}}};
  // Each 2 x 1 texture is 32 bytes decoded: the budget takes one.
  const RenderScene s = load_render_scene(w.write_embedded(dir, "limits.gltf"), {.textures = TextureLimits{int64_t(1) << 20, 40}});
  ASSERT_EQ(s.textures.size(), 1u) << all_warnings(s);
  EXPECT_EQ(s.materials.at(0).base_color_texture.texture, -1);
  EXPECT_EQ(s.materials.at(0).metallic_roughness_texture.texture, 0);
  EXPECT_EQ(s.materials.at(0).normal_texture.texture, -1);
  EXPECT_TRUE(any_warning_contains(s, "declared size 4096x4096 is over the limit of 1048576 pixels per texture"))
      << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "decoded-texture budget")) << all_warnings(s);
  EXPECT_EQ(s.warnings.size(), 2u) << all_warnings(s);
}

TEST(RenderSceneLoader, ExternalFilesAreReadBesideTheGltfOnlyNotFromTheWorkingFolder) {
  // tinygltf also looks in the process's working folder; the glTF specification resolves URIs against the file.
  const std::string probe = "dacrt-loader-probe-" + std::to_string(::getpid()) + ".png";
  const std::vector<uint8_t> png = make_png(2, 1, kTexels);
  std::ofstream(probe, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  const int texture = add_uri_image(w, probe);
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}}}}};
  const RenderScene s = load_render_scene(w.write_external(dir, "beside.gltf", "beside.bin"));
  std::filesystem::remove(probe);
  EXPECT_EQ(s.textures.size(), 0u);
  EXPECT_TRUE(any_warning_contains(s, probe)) << all_warnings(s);
}

TEST(RenderSceneLoader, WarnsAboutExtensionsItIgnores) {
  TempDir dir;
  GltfWriter w = triangle_with_material({{"extensions", {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.0}}}}}});
  w.doc["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_ior"};
  const RenderScene s = load_render_scene(w.write_embedded(dir, "clearcoat.gltf"));
  ASSERT_EQ(s.warnings.size(), 1u) << all_warnings(s);
  EXPECT_NE(s.warnings[0].find("KHR_materials_clearcoat"), std::string::npos);
}

TEST(RenderSceneLoader, ClampsFactorsOutsideTheirRangesWithAWarning) {
  TempDir dir;
  GltfWriter w = triangle_with_material({{"pbrMetallicRoughness", {{"roughnessFactor", 1.5}, {"metallicFactor", -0.5}}},
                                         {"extensions", {{"KHR_materials_ior", {{"ior", 0.5}}}}}});
  const RenderScene s = load_render_scene(w.write_embedded(dir, "clamp.gltf"));
  EXPECT_EQ(s.materials[0].roughness, 1.f);
  EXPECT_EQ(s.materials[0].metallic, 0.f);
  EXPECT_EQ(s.materials[0].ior, 1.f);
  EXPECT_EQ(s.warnings.size(), 3u) << all_warnings(s);
}

// ---- Damaged files

TEST(RenderSceneLoader, DamagedFilesLoadConsistentlyOrThrowSceneErrorNeverAnythingElse) {
  // A file with every part the loader reads, then random byte damage, as GltfErrors does for geometry: each
  // damaged file either loads into a scene the renderer can use as it is, or gives a SceneError.
  GltfWriter w = triangle_with_material(json::object());
  const int texture = add_embedded_png(w, make_png(2, 1, kTexels));
  w.doc["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}},
                                                     {"metallicRoughnessTexture", {{"index", texture}}}}},
                           {"extensions", {{"KHR_materials_ior", {{"ior", 1.4}}}}}};
  w.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = w.add_positions({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  w.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}}};
  w.doc["nodes"][0]["children"] = {w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
                                               {"rotation", {0.0, 0.3, 0.0, 0.95}}})};
  TempDir dir;
  SplitMix64 rng(77);
  for (const bool glb : {true, false}) {
    const std::string original = glb ? w.write_glb(dir, "original.glb") : w.write_embedded(dir, "original.gltf");
    expect_consistent(load_render_scene(original));
    const std::string bytes = st::read_bytes(original);
    int loaded = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const std::string path = dir.file(glb ? "damaged.glb" : "damaged.gltf");
      st::write_text(path, st::damaged_copy(bytes, glb, rng));
      try {
        const RenderScene s = load_render_scene(path);
        SCOPED_TRACE("trial " + std::to_string(trial));
        expect_consistent(s);
        ++loaded;
      } catch (const SceneError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "trial " << trial << ": not a SceneError: " << e.what();
      }
    }
    EXPECT_LT(loaded, 200) << "damage that never fails means the damage is not reaching the loader";
    EXPECT_GT(loaded, 0) << "some damage (in unused bytes, or repairable values) still loads";
  }
}

// ---- The real scene

TEST(RenderSceneLoader, LoadsTheBunny) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/bunny.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  // The file has no NORMAL: flat-shaded by default (glTF 2.0 §3.7.2.1), every vertex normal zero.
  for (const Vec3f& n : load_render_scene(path).normals) ASSERT_EQ(length(n), 0.f);
  const RenderScene s = load_render_scene(path, {.smooth_missing_normals = true});
  EXPECT_EQ(s.mesh.triangle_count(), 69630u);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.triangle_material, std::vector<uint32_t>(69630, 0));
  ASSERT_EQ(s.normals.size(), s.mesh.positions.size());
  EXPECT_EQ(s.uvs.size(), 2 * s.mesh.positions.size());
  for (const Vec3f& n : s.normals) ASSERT_NEAR(length(n), 1.f, 1e-5f);
  // With smooth normals computed, they face the same way as the triangles around them on average.
  size_t agreeing = 0;
  for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    const Vec3f g = cross(s.mesh.vertex(t, 1) - s.mesh.vertex(t, 0), s.mesh.vertex(t, 2) - s.mesh.vertex(t, 0));
    Vec3f sum = s.normals[s.mesh.indices[3 * t]] + s.normals[s.mesh.indices[3 * t + 1]];
    sum += s.normals[s.mesh.indices[3 * t + 2]];
    agreeing += dot(sum, g) > 0.f;
  }
  EXPECT_GT(agreeing, s.mesh.triangle_count() * 99 / 100);
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.cameras.empty());
}

}  // namespace
}  // namespace dacrt
