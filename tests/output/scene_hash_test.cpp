// SHA-256 against the FIPS 180-4 / NIST example digests, and the scene hash's rules: a file's bytes (what
// sha256sum prints), a .gltf's external buffer included, a built-in scene's content.

#include <gtest/gtest.h>

#include <string>

#include "output/scene_hash.h"
#include "output/sha256.h"
#include "cli/cli_test_support.h"

namespace dacrt::output {
namespace {

TEST(Sha256, NistExampleDigests) {
  EXPECT_EQ(sha256_hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the padding spills into a second block.
  const std::string two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  EXPECT_EQ(sha256_hex(two_blocks.data(), two_blocks.size()),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a', fed in uneven pieces to exercise the buffering.
  Sha256 hash;
  const std::string piece(997, 'a');
  size_t fed = 0;
  while (fed < 1000000) {
    const size_t n = std::min(piece.size(), size_t(1000000) - fed);
    hash.update(piece.data(), n);
    fed += n;
  }
  EXPECT_EQ(hash.finish_hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(SceneHash, GltfFilesHashTheirBytesAndExternalBuffers) {
  scene_testing::TempDir dir;
  scene_testing::GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(scene_testing::unit_triangle()));
  w.set_scene({w.add_node({{"mesh", mesh}})});
  const std::string glb = w.write_glb(dir, "t.glb");
  const RenderScene unused;
  const std::string bytes = cli_testing::read_text(glb);
  EXPECT_EQ(scene_hash(glb, unused), "sha256:" + sha256_hex(bytes.data(), bytes.size()));
  EXPECT_TRUE(is_gltf_path("A.GLB") && is_gltf_path("x.gltf") && !is_gltf_path("cornell"));

  const std::string gltf = w.write_external(dir, "t.gltf", "t.bin");
  const std::string before = scene_hash(gltf, unused);
  const std::string text = cli_testing::read_text(gltf);
  EXPECT_NE(before, "sha256:" + sha256_hex(text.data(), text.size())) << "the external buffer is not included";
  w.bin[0] ^= 1;  // the same .gltf text, a different .bin
  w.write_external(dir, "t.gltf", "t.bin");
  EXPECT_NE(scene_hash(gltf, unused), before);
}

TEST(SceneHash, BuiltinScenesHashTheirContent) {
  RenderScene scene;
  scene.mesh.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  scene.triangle_material = {0};
  scene.materials.resize(1);
  const std::string original = scene_hash("cornell", scene);
  EXPECT_EQ(original.size(), 7u + 64u);
  EXPECT_EQ(scene_hash("cornell", scene), original);
  RenderScene moved = scene;
  moved.mesh.positions[1].x = 1.0001f;
  EXPECT_NE(scene_hash("cornell", moved), original);
  RenderScene brighter = scene;
  brighter.materials[0].emissive[0] = 1.f;
  EXPECT_NE(scene_hash("cornell", brighter), original);
}

}  // namespace
}  // namespace dacrt::output
