// UploadScene, GetScene, ListScenes and DeleteScene against the real dacrt-server: uploads in several chunks land
// under the SHA-256 of their bytes, and what the server lists and deletes is what was uploaded.
#include <algorithm>

#include <gtest/gtest.h>

#include "output/sha256.h"
#include "tests/server/grpc/grpc_test_client.h"
#include "tests/server/support/test_archive.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing::grpc_client {
namespace {

class GrpcScenes : public SharedServerTest<GrpcScenes> {
 public:
  static std::vector<std::string> server_args() { return {}; }
};

bool lists_scene(Stub& stub, const std::string& id) {
  v1::ListScenesResponse list;
  const grpc::Status status = stub.ListScenes(call_context().get(), {}, &list);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return std::any_of(list.scenes().begin(), list.scenes().end(), [&](const v1::Scene& s) { return s.id() == id; });
}

TEST_F(GrpcScenes, GlbUploadedInChunksIsStoredUnderItsSha256) {
  const std::string glb = make_test_glb();
  const size_t chunk_bytes = glb.size() / 4 + 1;  // four chunks, the first one named
  v1::Scene scene;
  const grpc::Status status = upload_scene(stub(), *call_context(), {{"two-boxes.glb", glb}}, chunk_bytes, &scene);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(scene.id(), output::sha256_hex(glb.data(), glb.size()));
  EXPECT_EQ(scene.name(), "two-boxes.glb");
  EXPECT_FALSE(scene.builtin());
  EXPECT_EQ(scene.triangles(), 14u);  // the quad floor and the box
  EXPECT_EQ(scene.cameras(), 1u);
  EXPECT_EQ(scene.lights(), 1u);
  EXPECT_EQ(scene.size_bytes(), glb.size());
  EXPECT_LT(scene.bounds().min().x(), scene.bounds().max().x());
  EXPECT_LT(scene.bounds().min().y(), scene.bounds().max().y());
  EXPECT_FALSE(scene.effects().empty());
  EXPECT_FALSE(scene.created_at().empty());

  // The same bytes again, cut differently: the same scene (content-addressed), stored once.
  v1::Scene again;
  ASSERT_TRUE(upload_scene(stub(), *call_context(), {{"two-boxes.glb", glb}}, 100, &again).ok());
  EXPECT_EQ(again.id(), scene.id());
  v1::ListScenesResponse list;
  ASSERT_TRUE(stub().ListScenes(call_context().get(), {}, &list).ok());
  EXPECT_EQ(std::count_if(list.scenes().begin(), list.scenes().end(),
                          [&](const v1::Scene& s) { return s.id() == scene.id(); }),
            1);
}

TEST_F(GrpcScenes, GltfWithItsBufferIsOneSceneHashedOverBothFiles) {
  std::string bin;
  const std::string gltf = make_test_gltf("geometry.bin", &bin);
  v1::Scene scene;
  // Small chunks, so both files span several.
  const grpc::Status status =
      upload_scene(stub(), *call_context(), {{"two-boxes.gltf", gltf}, {"geometry.bin", bin}}, 64, &scene);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const std::string both = gltf + bin;
  EXPECT_EQ(scene.id(), output::sha256_hex(both.data(), both.size()));
  EXPECT_EQ(scene.name(), "two-boxes.gltf");
  EXPECT_EQ(scene.triangles(), 14u);
  EXPECT_EQ(scene.size_bytes(), both.size());
}

TEST_F(GrpcScenes, BuiltInCornellBoxIsListedFirstAndCanBeFetched) {
  v1::ListScenesResponse list;
  ASSERT_TRUE(stub().ListScenes(call_context().get(), {}, &list).ok());
  ASSERT_FALSE(list.scenes().empty());
  EXPECT_EQ(list.scenes(0).id(), "cornell");
  EXPECT_TRUE(list.scenes(0).builtin());

  v1::GetSceneRequest request;
  request.set_id("cornell");
  v1::Scene scene;
  const grpc::Status status = stub().GetScene(call_context().get(), request, &scene);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(scene.id(), "cornell");
  EXPECT_TRUE(scene.builtin());
  EXPECT_GT(scene.triangles(), 0u);
  EXPECT_EQ(scene.triangles(), list.scenes(0).triangles());
}

TEST_F(GrpcScenes, GetSceneReturnsWhatTheUploadReturned) {
  v1::Scene uploaded;
  ASSERT_TRUE(upload_scene(stub(), *call_context(), {{"boxes.glb", make_test_glb()}}, 1 << 20, &uploaded).ok());
  v1::GetSceneRequest request;
  request.set_id(uploaded.id());
  v1::Scene fetched;
  const grpc::Status status = stub().GetScene(call_context().get(), request, &fetched);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(fetched.id(), uploaded.id());
  EXPECT_EQ(fetched.triangles(), uploaded.triangles());
  EXPECT_EQ(fetched.size_bytes(), uploaded.size_bytes());
  EXPECT_EQ(fetched.bounds().max().y(), uploaded.bounds().max().y());
}

TEST_F(GrpcScenes, DeletedSceneIsGoneAndBuiltInOneCannotBeDeleted) {
  std::string bin;
  const std::string gltf = make_test_gltf("delete-me.bin", &bin);
  v1::Scene scene;
  ASSERT_TRUE(
      upload_scene(stub(), *call_context(), {{"delete-me.gltf", gltf}, {"delete-me.bin", bin}}, 1 << 20, &scene)
          .ok());
  ASSERT_TRUE(lists_scene(stub(), scene.id()));

  v1::DeleteSceneRequest request;
  request.set_id(scene.id());
  v1::DeleteSceneResponse deleted;
  const grpc::Status status = stub().DeleteScene(call_context().get(), request, &deleted);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_FALSE(lists_scene(stub(), scene.id()));
  v1::GetSceneRequest get;
  get.set_id(scene.id());
  v1::Scene gone;
  EXPECT_EQ(stub().GetScene(call_context().get(), get, &gone).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(stub().DeleteScene(call_context().get(), request, &deleted).error_code(), grpc::StatusCode::NOT_FOUND);

  request.set_id("cornell");
  EXPECT_EQ(stub().DeleteScene(call_context().get(), request, &deleted).error_code(),
            grpc::StatusCode::ALREADY_EXISTS);  // conflict: built in
  EXPECT_TRUE(lists_scene(stub(), "cornell"));
}

TEST_F(GrpcScenes, ExporterFolderUploadsWithItsFoldersOrAsOneArchive) {
  std::vector<SceneFile> files;
  std::vector<ArchiveEntry> entries;
  for (const auto& [path, bytes] : make_exporter_folder({"textures/base.png", "textures/normal.png"},
                                                        {"textures/normal.png"})) {
    files.push_back({"Lantern/" + path, bytes});
    entries.push_back({"Lantern/" + path, bytes});
  }
  v1::Scene scene;
  const grpc::Status status = upload_scene(stub(), *call_context(), files, 1 << 10, &scene);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(scene.name(), "Lantern");
  EXPECT_EQ(scene.file(), "Lantern/scene.gltf");
  EXPECT_EQ(scene.textures(), 1u);  // the missing one is a warning
  EXPECT_TRUE(std::any_of(scene.warnings().begin(), scene.warnings().end(),
                          [](const std::string& w) { return w.find("textures/normal.png") != std::string::npos; }));

  // The same folder zipped: the same scene (its files decide the id), already stored.
  v1::Scene zipped;
  ASSERT_TRUE(upload_scene(stub(), *call_context(), {{"lantern.zip", make_archive(ArchiveFormat::zip, entries)}}, 1 << 10,
                           &zipped)
                  .ok());
  EXPECT_EQ(zipped.id(), scene.id());

  // A name in the first chunk; a hostile archive is refused naming the entry.
  std::vector<SceneFile> other;
  for (const auto& [path, bytes] : make_exporter_folder({"textures/other.png"})) other.push_back({path, bytes});
  v1::Scene named;
  ASSERT_TRUE(upload_scene(stub(), *call_context(), other, 1 << 10, &named, "Boxes").ok());
  EXPECT_EQ(named.name(), "Boxes");
  entries.push_back({"../escape.bin", "x"});
  v1::Scene refused;
  const grpc::Status escape = upload_scene(stub(), *call_context(),
                                           {{"evil.zip", make_archive(ArchiveFormat::zip, entries)}}, 1 << 20, &refused);
  EXPECT_EQ(escape.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(escape.error_message().find("'../escape.bin'"), std::string::npos) << escape.error_message();
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
