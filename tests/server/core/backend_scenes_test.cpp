// Scene uploads through the in-process Backend: content-addressed ids, idempotent uploads, the URI sandbox, the
// loader's verdict, listing and deletion.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "output/sha256.h"
#include "server/core/message_text.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

std::string sha256_of(const std::string& bytes) { return output::sha256_hex(bytes.data(), bytes.size()); }

/// The test .gltf with its first buffer's URI replaced.
std::string gltf_with_buffer_uri(const std::string& uri, std::string* bin) {
  nlohmann::json doc = nlohmann::json::parse(make_test_gltf("scene.bin", bin));
  doc["buffers"][0]["uri"] = uri;
  return doc.dump();
}

ApiError upload_error(Backend& backend, std::vector<UploadedFile> files) {
  return api_error_of([&] { backend.upload_scene(std::move(files)); });
}

TEST(BackendScenes, BuiltinCornellIsAlwaysThere) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::vector<v1::Scene> scenes = backend.list_scenes();
  ASSERT_EQ(scenes.size(), 1u);
  const v1::Scene& cornell = scenes[0];
  EXPECT_EQ(cornell.id(), "cornell");
  EXPECT_TRUE(cornell.builtin());
  EXPECT_GT(cornell.triangles(), 10u);
  EXPECT_EQ(cornell.cameras(), 1u);
  EXPECT_FALSE(cornell.effects().empty());
  EXPECT_LT(cornell.bounds().min().x(), cornell.bounds().max().x());
  EXPECT_EQ(backend.get_scene("cornell").id(), "cornell");
}

TEST(BackendScenes, GlbUploadIsContentAddressed) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string glb = make_test_glb();
  const UploadResult first = backend.upload_scene({{"test.glb", glb}});
  EXPECT_TRUE(first.created);
  EXPECT_EQ(first.scene.id(), sha256_of(glb));  // what `sha256sum test.glb` prints
  EXPECT_EQ(first.scene.name(), "test.glb");
  EXPECT_FALSE(first.scene.builtin());
  EXPECT_EQ(first.scene.triangles(), 14u);
  EXPECT_EQ(first.scene.cameras(), 1u);
  EXPECT_EQ(first.scene.lights(), 1u);
  EXPECT_EQ(first.scene.materials(), 2u);
  EXPECT_EQ(first.scene.size_bytes(), glb.size());
  EXPECT_DOUBLE_EQ(first.scene.bounds().min().x(), -2.0);
  EXPECT_DOUBLE_EQ(first.scene.bounds().max().y(), 1.0);
  bool direct_lighting = false;
  for (const v1::Effect& effect : first.scene.effects()) {
    if (effect.name() == "direct_lighting") direct_lighting = effect.enabled();
  }
  EXPECT_TRUE(direct_lighting);  // the point light

  const UploadResult again = backend.upload_scene({{"renamed.glb", glb}});
  EXPECT_FALSE(again.created);
  EXPECT_EQ(again.scene.id(), first.scene.id());
  EXPECT_EQ(again.scene.name(), "test.glb");  // the stored scene, as it was first uploaded

  const std::vector<v1::Scene> scenes = backend.list_scenes();
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].id(), "cornell");
  EXPECT_EQ(scenes[1].id(), first.scene.id());
  EXPECT_EQ(backend.get_scene(first.scene.id()).triangles(), 14u);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(data.path()) / "scenes" / first.scene.id() / "test.glb"));
  EXPECT_TRUE(std::filesystem::is_empty(std::filesystem::path(data.path()) / "uploads"));
}

TEST(BackendScenes, GltfWithBinIsHashedLikeDacrtRender) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  std::string bin;
  const std::string gltf = make_test_gltf("scene data.bin", &bin);
  // The .gltf's bytes, then its buffers' (output::scene_hash's rule).
  const std::string expected = sha256_of(gltf + bin);
  nlohmann::json doc = nlohmann::json::parse(gltf);
  doc["buffers"][0]["uri"] = "scene%20data.bin";  // URIs are percent-encoded
  const std::string encoded = doc.dump();
  const UploadResult result = backend.upload_scene({{"scene.gltf", encoded}, {"scene data.bin", bin}});
  EXPECT_TRUE(result.created);
  EXPECT_EQ(result.scene.id(), sha256_of(encoded + bin));
  EXPECT_NE(result.scene.id(), expected);  // different .gltf bytes, different id
  EXPECT_EQ(result.scene.triangles(), 14u);
  EXPECT_EQ(result.scene.size_bytes(), encoded.size() + bin.size());
  // Changing only the buffer changes the id.
  std::string other_bin = bin;
  other_bin[0] ^= 1;
  const UploadResult changed = backend.upload_scene({{"scene.gltf", encoded}, {"scene data.bin", other_bin}});
  EXPECT_NE(changed.scene.id(), result.scene.id());
}

TEST(BackendScenes, DataUriBuffersAreAccepted) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  std::string bin;
  make_test_gltf("x.bin", &bin);
  static const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string encoded;
  for (size_t i = 0; i < bin.size(); i += 3) {
    const uint32_t n = (uint32_t(uint8_t(bin[i])) << 16) | (i + 1 < bin.size() ? uint8_t(bin[i + 1]) << 8 : 0) |
                       (i + 2 < bin.size() ? uint8_t(bin[i + 2]) : 0);
    encoded += kBase64[(n >> 18) & 63];
    encoded += kBase64[(n >> 12) & 63];
    encoded += i + 1 < bin.size() ? kBase64[(n >> 6) & 63] : '=';
    encoded += i + 2 < bin.size() ? kBase64[n & 63] : '=';
  }
  std::string ignored;
  const std::string gltf = gltf_with_buffer_uri("data:application/octet-stream;base64," + encoded, &ignored);
  const UploadResult result = backend.upload_scene({{"inline.gltf", gltf}});
  EXPECT_EQ(result.scene.triangles(), 14u);
  EXPECT_EQ(result.scene.id(), sha256_of(gltf));
}

TEST(BackendScenes, UrisOutsideTheUploadAreRefused) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  // A real file beside the data folder that a path escape would reach.
  std::string bin;
  make_test_gltf("x.bin", &bin);
  for (const std::string uri : {"../x.bin", "/etc/passwd", "sub/x.bin", "missing.bin", "%2e%2e%2fx.bin",
                                "..%2Fx.bin", "x.bin%00", "file:///etc/passwd", ".", "", "a+b.bin",
                                "data:text/html,<b>hi</b>", "%zz.bin"}) {
    std::string ignored;
    const ApiError error = upload_error(backend, {{"scene.gltf", gltf_with_buffer_uri(uri, &ignored)}, {"x.bin", bin}});
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << uri;
    EXPECT_EQ(error.field(), "buffers[0].uri") << uri << ": " << error.what();
  }
  EXPECT_EQ(backend.list_scenes().size(), 1u);
  EXPECT_TRUE(std::filesystem::is_empty(std::filesystem::path(data.path()) / "uploads"));
}

TEST(BackendScenes, ImageUrisAreCheckedToo) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  std::string bin;
  nlohmann::json doc = nlohmann::json::parse(make_test_gltf("x.bin", &bin));
  doc["images"] = {{{"uri", "../../secret.png"}}};
  const ApiError error = upload_error(backend, {{"scene.gltf", doc.dump()}, {"x.bin", bin}});
  EXPECT_EQ(error.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(error.field(), "images[0].uri");
  EXPECT_NE(std::string(error.what()).find("../../secret.png"), std::string::npos) << error.what();
}

TEST(BackendScenes, BadFileSetsAreRefused) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string glb = make_test_glb();
  std::string bin;
  const std::string gltf = make_test_gltf("x.bin", &bin);
  struct Case {
    const char* what;
    std::vector<UploadedFile> files;
    const char* field;
  };
  const std::vector<Case> cases = {
      {"no files", {}, "scene"},
      {"two glb", {{"a.glb", glb}, {"b.glb", glb}}, "scene"},
      {"glb and gltf", {{"a.glb", glb}, {"b.gltf", gltf}, {"x.bin", bin}}, "scene"},
      {"no scene file", {{"x.bin", bin}}, "scene"},
      {"buffer not sent", {{"scene.gltf", gltf}}, "buffers[0].uri"},
      {"file not named by the scene", {{"a.glb", glb}, {"extra.bin", bin}}, "scene"},
      {"duplicate name", {{"scene.gltf", gltf}, {"x.bin", bin}, {"x.bin", bin}}, "x.bin"},
      {"parent folder", {{"../a.glb", glb}}, "../a.glb"},
      {"parent folder inside", {{"sub/../a.glb", glb}}, "sub/../a.glb"},
      {"drive letter", {{"C:/a.glb", glb}}, "C:/a.glb"},
      {"url", {{"http://host/a.glb", glb}}, "http://host/a.glb"},
      {"empty folder name", {{"sub//a.glb", glb}}, "sub//a.glb"},
      {"hidden folder", {{".git/a.glb", glb}}, ".git/a.glb"},
      {"file where a folder must be", {{"scene.gltf", gltf}, {"x.bin", bin}, {"x.bin/y.bin", bin}}, "x.bin/y.bin"},
      {"absolute", {{"/tmp/a.glb", glb}}, "/tmp/a.glb"},
      {"backslash", {{"..\\a.glb", glb}}, "..\\a.glb"},
      {"empty name", {{"", glb}}, ""},
      {"hidden", {{".a.glb", glb}}, ".a.glb"},
      {"control character", {{"a\n.glb", glb}}, "a\n.glb"},
      {"invalid utf-8", {{"a\xff.glb", glb}}, "a\xff.glb"},
      {"long name", {{std::string(300, 'a') + ".glb", glb}}, ""},
      {"reserved name", {{"scene.gltf", gltf}, {"scene.json", bin}}, "scene.json"},
  };
  for (const Case& c : cases) {
    const ApiError error = upload_error(backend, c.files);
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << c.what << ": " << error.what();
    if (std::string(c.what) != "long name") {
      EXPECT_EQ(error.field(), c.field) << c.what << ": " << error.what();
    }
  }
  EXPECT_EQ(backend.list_scenes().size(), 1u);
}

TEST(BackendScenes, BrokenGlbIsRefusedWithTheLoadersMessage) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string glb = make_test_glb();
  const std::vector<std::pair<std::string, std::string>> broken = {
      {"truncated", glb.substr(0, glb.size() / 2)},
      {"header only", glb.substr(0, 12)},
      {"not a glb", std::string("this is not a glTF file at all")},
      {"corrupted json", [&] {
         std::string bytes = glb;
         bytes[20] = 'X';  // the JSON chunk's first byte
         return bytes;
       }()},
      {"empty", std::string()},
      {"invalid utf-8 in the json", [&] {
         std::string bytes = glb;
         bytes[20] = '\xff';  // the parser's message quotes what it read
         return bytes;
       }()},
  };
  for (const auto& [what, bytes] : broken) {
    const ApiError error = upload_error(backend, {{"model.glb", bytes}});
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << what;
    EXPECT_EQ(error.field(), "model.glb") << what;
    const std::string message = error.what();
    // The loader's words, about the client's file name, and nothing of the server's folders.
    EXPECT_EQ(message.rfind("model.glb: ", 0), 0u) << what << ": " << message;
    EXPECT_EQ(message.find(data.path()), std::string::npos) << what << ": " << message;
    EXPECT_EQ(message.find("uploads"), std::string::npos) << what << ": " << message;
    EXPECT_TRUE(is_valid_utf8(message)) << what << ": " << message;
  }
  EXPECT_TRUE(std::filesystem::is_empty(std::filesystem::path(data.path()) / "uploads"));
}

TEST(BackendScenes, UploadOverTheLimitIsTooLarge) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_upload_bytes = 100;
  Backend backend(config);
  EXPECT_EQ(upload_error(backend, {{"test.glb", make_test_glb()}}).code(), ErrorCode::payload_too_large);
}

TEST(BackendScenes, DeleteRefusesBuiltinAndScenesInUse) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  EXPECT_EQ(api_error_of([&] { backend.delete_scene("cornell"); }).code(), ErrorCode::conflict);
  EXPECT_EQ(api_error_of([&] { backend.delete_scene(std::string(64, 'b')); }).code(), ErrorCode::not_found);
  EXPECT_EQ(api_error_of([&] { backend.delete_scene("../../jobs"); }).code(), ErrorCode::not_found);
  EXPECT_EQ(api_error_of([&] { backend.get_scene("nope"); }).code(), ErrorCode::not_found);

  const std::string id = backend.upload_scene({{"test.glb", make_test_glb()}}).scene.id();
  const std::string blocker = backend.submit_job(long_job()).job.id();
  const std::string job = backend.submit_job(tiny_job(id)).job.id();  // queued behind the blocker
  const ApiError in_use = api_error_of([&] { backend.delete_scene(id); });
  EXPECT_EQ(in_use.code(), ErrorCode::conflict);
  EXPECT_NE(std::string(in_use.what()).find(job), std::string::npos) << in_use.what();
  backend.cancel_job(blocker);
  ASSERT_EQ(wait_until_final(backend, job).state(), v1::JOB_STATE_SUCCEEDED);

  backend.delete_scene(id);
  EXPECT_EQ(api_error_of([&] { backend.get_scene(id); }).code(), ErrorCode::not_found);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(data.path()) / "scenes" / id));
  EXPECT_EQ(api_error_of([&] { backend.submit_job(tiny_job(id)); }).code(), ErrorCode::not_found);
  // Its finished job's files are still served, and the scene can be uploaded again.
  EXPECT_GT(backend.output_file(job, v1::OUTPUT_KIND_EXR).size_bytes, 0u);
  EXPECT_TRUE(backend.upload_scene({{"test.glb", make_test_glb()}}).created);
}

TEST(BackendScenes, JobFailsWithTheErrorWhenItsSceneCannotBeLoaded) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.loaded_scene_cache = 0;  // every job loads from disk
  Backend backend(config);
  const std::string id = backend.upload_scene({{"test.glb", make_test_glb()}}).scene.id();
  const std::string blocker = backend.submit_job(long_job()).job.id();
  const std::string job = backend.submit_job(tiny_job(id)).job.id();
  // The stored file goes bad behind the server's back (a disk error, an operator's mistake).
  std::filesystem::resize_file(std::filesystem::path(data.path()) / "scenes" / id / "test.glb", 30);
  backend.cancel_job(blocker);
  const v1::Job failed = wait_until_final(backend, job);
  EXPECT_EQ(failed.state(), v1::JOB_STATE_FAILED);
  EXPECT_NE(failed.error().find("test.glb"), std::string::npos) << failed.error();
  EXPECT_EQ(failed.history(failed.history_size() - 1).reason(), failed.error());
  EXPECT_EQ(api_error_of([&] { backend.output_file(job, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_ready);
}

}  // namespace
}  // namespace dacrt::server::testing
