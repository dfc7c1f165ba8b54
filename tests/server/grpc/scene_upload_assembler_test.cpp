// UploadScene's chunk stream -> files: names start files, data continues them, and the limit holds on the chunk
// that crosses it.
#include "server/grpc/scene_upload_assembler.h"

#include <gtest/gtest.h>

#include "server/core/api_error.h"

namespace dacrt::server {
namespace {

v1::SceneChunk chunk(const std::string& file_name, const std::string& data) {
  v1::SceneChunk result;
  result.set_file_name(file_name);
  result.set_data(data);
  return result;
}

ErrorCode error_of(SceneUploadAssembler& assembler, const v1::SceneChunk& next, std::string* field = nullptr) {
  try {
    assembler.add(next);
  } catch (const ApiError& error) {
    if (field) *field = error.field();
    return error.code();
  }
  ADD_FAILURE() << "add() accepted the chunk";
  return ErrorCode::internal;
}

TEST(SceneUploadAssembler, NamedChunksStartFilesAndOthersContinueThem) {
  SceneUploadAssembler assembler(1000);
  assembler.add(chunk("scene.gltf", "{\"asset\""));
  assembler.add(chunk("", ":{}}"));
  assembler.add(chunk("scene.bin", ""));
  assembler.add(chunk("", "abc"));
  assembler.add(chunk("", "def"));
  EXPECT_EQ(assembler.total_bytes(), 10u + 8 + 4 + 9 + 3 + 3);  // names and data
  const std::vector<UploadedFile> files = assembler.take_files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].name, "scene.gltf");
  EXPECT_EQ(files[0].bytes, "{\"asset\":{}}");
  EXPECT_EQ(files[1].name, "scene.bin");
  EXPECT_EQ(files[1].bytes, "abcdef");
}

TEST(SceneUploadAssembler, DataBeforeAnyFileNameIsRefusedNamingTheField) {
  SceneUploadAssembler assembler(1000);
  std::string field;
  EXPECT_EQ(error_of(assembler, chunk("", "glTF"), &field), ErrorCode::invalid_argument);
  EXPECT_EQ(field, "fileName");
}

TEST(SceneUploadAssembler, TotalUpToTheLimitIsAcceptedAndOneByteMoreIsNot) {
  SceneUploadAssembler assembler(20);
  assembler.add(chunk("a.glb", std::string(10, 'x')));  // 15 bytes
  assembler.add(chunk("", std::string(5, 'y')));         // 20: exactly the limit
  EXPECT_EQ(error_of(assembler, chunk("", "z")), ErrorCode::payload_too_large);
}

TEST(SceneUploadAssembler, FileNamesCountTowardTheLimit) {
  SceneUploadAssembler assembler(8);
  EXPECT_EQ(error_of(assembler, chunk("long-name.glb", "")), ErrorCode::payload_too_large);
}

TEST(SceneUploadAssembler, TheFirstChunkNamesTheSceneAndFoldersStayInFileNames) {
  SceneUploadAssembler assembler(1000);
  v1::SceneChunk first = chunk("Helmet/scene.gltf", "{}");
  first.set_name("Damaged helmet");
  assembler.add(first);
  assembler.add(chunk("Helmet/textures/a.png", "png"));
  EXPECT_EQ(assembler.scene_name(), "Damaged helmet");
  v1::SceneChunk late = chunk("", "x");
  late.set_name("Other");
  std::string field;
  EXPECT_EQ(error_of(assembler, late, &field), ErrorCode::invalid_argument);
  EXPECT_EQ(field, "name");
  const std::vector<UploadedFile> files = assembler.take_files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1].name, "Helmet/textures/a.png");
}

TEST(SceneUploadAssembler, FilesPastTheFileLimitAreRefused) {
  SceneUploadAssembler assembler(1000, 2);
  assembler.add(chunk("a", ""));
  assembler.add(chunk("b", ""));
  EXPECT_EQ(error_of(assembler, chunk("c", "")), ErrorCode::payload_too_large);
}

}  // namespace
}  // namespace dacrt::server
