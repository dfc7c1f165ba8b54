// Unpacking an uploaded archive (scene_archive.h) on its own: what comes out of a zip, a tar and a tar.gz, and
// every hostile entry refused with a message naming it, archives built here with libarchive's writer.

#include <gtest/gtest.h>

#include "server/core/api_error.h"
#include "server/core/scene_archive.h"
#include "tests/server/support/test_archive.h"

namespace dacrt::server::testing {
namespace {

using Kind = ArchiveEntry::Kind;

constexpr ArchiveLimits kLimits{uint64_t(1) << 20, 100};

ApiError unpack_error(const std::string& name, const std::string& bytes, ArchiveLimits limits = kLimits) {
  try {
    unpack_scene_archive({name, bytes}, limits);
  } catch (const ApiError& error) {
    return error;
  }
  ADD_FAILURE() << name << " was unpacked";
  return ApiError(ErrorCode::internal, "no error");
}

TEST(SceneArchive, ArchiveNames) {
  for (const char* name : {"a.zip", "A.ZIP", "a.tar", "a.tar.gz", "a.tgz", "dir/a.zip"}) {
    EXPECT_TRUE(is_scene_archive_name(name)) << name;
  }
  for (const char* name : {"a.glb", "a.gltf", "a.gz", "a.zip.png", "zip"}) EXPECT_FALSE(is_scene_archive_name(name)) << name;
}

TEST(SceneArchive, FilesComeOutWithTheirFoldersInEveryFormat) {
  const std::vector<ArchiveEntry> entries = {{"model/", "", Kind::folder},
                                             {"model/scene.gltf", "{}"},
                                             {"model/textures/a.png", "png bytes"},
                                             {"./readme.txt", "hello"},
                                             {"model/.DS_Store", "finder"},
                                             {"__MACOSX/model/._scene.gltf", "resource fork"}};
  for (const ArchiveFormat format : {ArchiveFormat::zip, ArchiveFormat::tar, ArchiveFormat::tar_gz}) {
    const UnpackedArchive out = unpack_scene_archive({"x.zip", make_archive(format, entries)}, kLimits);
    ASSERT_EQ(out.files.size(), 3u) << int(format);
    EXPECT_EQ(out.files[0].name, "model/scene.gltf");
    EXPECT_EQ(out.files[0].bytes, "{}");
    EXPECT_EQ(out.files[1].name, "model/textures/a.png");
    EXPECT_EQ(out.files[1].bytes, "png bytes");
    EXPECT_EQ(out.files[2].name, "readme.txt");  // tar's "./" is the archive's top, not a folder
    EXPECT_EQ(out.left_out, (std::vector<std::string>{"model/.DS_Store", "__MACOSX/model/._scene.gltf"}));
  }
}

TEST(SceneArchive, EscapingPathsAreRefusedNamingTheEntry) {
  for (const std::string path : {"../evil.bin", "model/../../evil.bin", "/etc/cron.d/evil", "C:/evil.bin",
                                 "..\\evil.bin", ".hidden/../../evil.bin"}) {
    for (const ArchiveFormat format : {ArchiveFormat::zip, ArchiveFormat::tar_gz}) {
      const ApiError error =
          unpack_error("evil.zip", make_archive(format, {{"scene.gltf", "{}"}, {path, "x"}}));
      EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << path;
      EXPECT_EQ(error.field(), "evil.zip") << path;
      EXPECT_NE(std::string(error.what()).find("evil"), std::string::npos) << path << ": " << error.what();
    }
  }
}

TEST(SceneArchive, BackslashesAreRefusedInTarsAndFolderSeparatorsInZips) {
  const ApiError in_tar = unpack_error("x.tar", make_archive(ArchiveFormat::tar, {{"model\\a.bin", "x"}}));
  EXPECT_NE(std::string(in_tar.what()).find("backslash"), std::string::npos) << in_tar.what();
  // libarchive's zip reader reads '\\' as the separator Windows archivers write, so this is a folder there.
  const UnpackedArchive zip =
      unpack_scene_archive({"x.zip", make_archive(ArchiveFormat::zip, {{"model\\a.bin", "x"}})}, kLimits);
  ASSERT_EQ(zip.files.size(), 1u);
  EXPECT_EQ(zip.files[0].name, "model/a.bin");
}

TEST(SceneArchive, LinksAreRefused) {
  const ApiError symlink = unpack_error(
      "links.zip", make_archive(ArchiveFormat::zip, {{"scene.gltf", "{}"}, {"scene.bin", "", Kind::symlink, "/etc/passwd"}}));
  EXPECT_EQ(symlink.code(), ErrorCode::invalid_argument);
  EXPECT_NE(std::string(symlink.what()).find("'scene.bin' is a symbolic link"), std::string::npos) << symlink.what();
  const ApiError in_tar = unpack_error(
      "links.tar", make_archive(ArchiveFormat::tar, {{"textures", "", Kind::symlink, "/"}}));
  EXPECT_NE(std::string(in_tar.what()).find("symbolic link"), std::string::npos) << in_tar.what();
  const ApiError hardlink = unpack_error(
      "links.tar", make_archive(ArchiveFormat::tar, {{"scene.gltf", "{}"}, {"scene.bin", "", Kind::hardlink, "/etc/shadow"}}));
  EXPECT_NE(std::string(hardlink.what()).find("'scene.bin' is a hard link"), std::string::npos) << hardlink.what();
}

TEST(SceneArchive, ZipBombStopsAtTheLimit) {
  // 64 MiB of zeros compress to about 64 KiB; the limit is 1 MiB of decompressed bytes.
  const std::string bomb = make_archive(ArchiveFormat::zip, {{"scene.bin", std::string(64 << 20, '\0')}});
  ASSERT_LT(bomb.size(), size_t(1) << 20);
  const ApiError error = unpack_error("bomb.zip", bomb);
  EXPECT_EQ(error.code(), ErrorCode::payload_too_large);
  EXPECT_NE(std::string(error.what()).find("decompressed"), std::string::npos) << error.what();
  // Hidden entries are read (and counted) too, though not kept.
  const ApiError hidden = unpack_error(
      "bomb.tar.gz", make_archive(ArchiveFormat::tar_gz, {{".cache/zeros", std::string(8 << 20, '\0')}}));
  EXPECT_EQ(hidden.code(), ErrorCode::payload_too_large);
}

TEST(SceneArchive, TooManyEntriesAreRefused) {
  std::vector<ArchiveEntry> entries;
  for (int i = 0; i < 101; ++i) entries.push_back({"f" + std::to_string(i), ""});
  const ApiError error = unpack_error("many.zip", make_archive(ArchiveFormat::zip, entries));
  EXPECT_EQ(error.code(), ErrorCode::payload_too_large);
  EXPECT_NE(std::string(error.what()).find("more than 100 entries"), std::string::npos) << error.what();
  entries.pop_back();
  EXPECT_EQ(unpack_scene_archive({"many.zip", make_archive(ArchiveFormat::zip, entries)}, kLimits).files.size(), 100u);
}

TEST(SceneArchive, BytesThatAreNoArchiveAreRefused) {
  for (const std::string& bytes : {std::string("not an archive"), std::string(1000, '\0').substr(0, 10),
                                   make_archive(ArchiveFormat::zip, {{"a", "b"}}).substr(0, 40)}) {
    const ApiError error = unpack_error("broken.zip", bytes);
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << error.what();
    EXPECT_EQ(std::string(error.what()).rfind("broken.zip: ", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace dacrt::server::testing
