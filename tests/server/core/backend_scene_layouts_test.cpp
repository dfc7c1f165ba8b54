// Scene uploads laid out as real exporters write them, through the in-process Backend: a scene.gltf beside its
// .bin and a textures/ folder (Blender, Sketchfab), sent file by file with their folders or as one .zip or
// .tar.gz (built here with libarchive's writer); hostile archives; a missing texture; names; the texture limits.

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "output/scene_hash.h"
#include "scene/gltf_render_scene_loader.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/test_archive.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

using Kind = ArchiveEntry::Kind;

std::vector<UploadedFile> as_upload(const std::vector<FolderFile>& folder, const std::string& prefix = "") {
  std::vector<UploadedFile> files;
  for (const auto& [path, bytes] : folder) files.push_back({prefix + path, bytes});
  return files;
}

std::vector<ArchiveEntry> as_entries(const std::vector<FolderFile>& folder, const std::string& prefix = "") {
  std::vector<ArchiveEntry> entries;
  for (const auto& [path, bytes] : folder) entries.push_back({prefix + path, bytes});
  return entries;
}

/// Writes the folder to disk and returns what dacrt-render writes as dacrt/sceneHash for its scene.gltf.
std::string dacrt_render_hash(const std::vector<FolderFile>& folder, const std::string& where) {
  for (const auto& [path, bytes] : folder) {
    const std::filesystem::path file = std::filesystem::path(where) / path;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
  }
  const std::string scene = where + "/scene.gltf";
  return output::scene_hash(scene, load_render_scene(scene));
}

bool has_warning_with(const v1::Scene& scene, const std::string& text) {
  for (const std::string& warning : scene.warnings()) {
    if (warning.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string all_warnings(const v1::Scene& scene) {
  std::string out;
  for (const std::string& warning : scene.warnings()) out += warning + "\n";
  return out;
}

TEST(BackendSceneLayouts, ExporterFolderWithSubFoldersIsStoredAndHashedLikeDacrtRender) {
  TemporaryFolder data, copy;
  ServiceConfig config = test_config(data.path());
  config.loaded_scene_cache = 0;  // the job loads the stored files from disk
  Backend backend(config);
  const std::vector<FolderFile> folder = make_exporter_folder();
  const UploadResult result = backend.upload_scene(as_upload(folder));
  ASSERT_TRUE(result.created);
  EXPECT_EQ("sha256:" + result.scene.id(), dacrt_render_hash(folder, copy.path()));
  EXPECT_EQ(result.scene.textures(), 1u) << all_warnings(result.scene);
  EXPECT_EQ(result.scene.file(), "scene.gltf");
  EXPECT_EQ(result.scene.name(), "scene.gltf");  // no folder around it to name it by
  const std::filesystem::path stored = std::filesystem::path(data.path()) / "scenes" / result.scene.id();
  EXPECT_TRUE(std::filesystem::is_regular_file(stored / "textures" / "base.png"));

  const v1::Job job = wait_until_final(backend, backend.submit_job(tiny_job(result.scene.id())).job.id());
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
}

TEST(BackendSceneLayouts, ZipAndTarGzOfTheFolderGiveTheSameScene) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::vector<FolderFile> folder = make_exporter_folder();
  const std::string id = backend.upload_scene(as_upload(folder, "DamagedHelmet/")).scene.id();

  TemporaryFolder other;
  Backend fresh(test_config(other.path()));
  std::vector<ArchiveEntry> entries = as_entries(folder, "DamagedHelmet/");
  entries.push_back({"DamagedHelmet/license.txt", "CC-BY 4.0"});
  entries.push_back({"__MACOSX/DamagedHelmet/._scene.gltf", "resource fork"});
  const UploadResult zipped = fresh.upload_scene({{"helmet.zip", make_archive(ArchiveFormat::zip, entries)}});
  ASSERT_TRUE(zipped.created);
  EXPECT_EQ(zipped.scene.id(), id);  // the scene's files decide, not the archive around them
  EXPECT_EQ(zipped.scene.name(), "helmet.zip");
  EXPECT_EQ(zipped.scene.file(), "DamagedHelmet/scene.gltf");
  EXPECT_EQ(zipped.scene.textures(), 1u) << all_warnings(zipped.scene);
  EXPECT_TRUE(has_warning_with(zipped.scene, "2 files of the archive are not named by the scene and were not "
                                             "stored: DamagedHelmet/license.txt, __MACOSX/DamagedHelmet/._scene.gltf"))
      << all_warnings(zipped.scene);
  const std::filesystem::path stored = std::filesystem::path(other.path()) / "scenes" / id;
  EXPECT_TRUE(std::filesystem::exists(stored / "DamagedHelmet" / "textures" / "base.png"));
  EXPECT_FALSE(std::filesystem::exists(stored / "DamagedHelmet" / "license.txt"));
  EXPECT_FALSE(std::filesystem::exists(stored / "__MACOSX"));
  EXPECT_EQ(zipped.scene.size_bytes(), backend.get_scene(id).size_bytes());

  // A generic archive name gives way to the folder of the generic scene.gltf; the tar.gz is the same scene.
  TemporaryFolder third;
  Backend tarred(test_config(third.path()));
  const UploadResult tgz =
      tarred.upload_scene({{"scene.tar.gz", make_archive(ArchiveFormat::tar_gz, as_entries(folder, "./DamagedHelmet/"))}});
  EXPECT_EQ(tgz.scene.id(), id);
  EXPECT_EQ(tgz.scene.name(), "DamagedHelmet");
  const v1::Job job = wait_until_final(tarred, tarred.submit_job(tiny_job(id)).job.id());
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
}

TEST(BackendSceneLayouts, HostileArchivesAreRefusedAndLeaveNothing) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_upload_bytes = 1 << 20;
  config.limits.max_upload_files = 50;
  Backend backend(config);
  const std::vector<FolderFile> folder = make_exporter_folder();
  const auto with = [&](ArchiveEntry extra) {
    std::vector<ArchiveEntry> entries = as_entries(folder);
    entries.push_back(std::move(extra));
    return entries;
  };
  std::vector<ArchiveEntry> many = as_entries(folder);
  for (int i = 0; i < 50; ++i) many.push_back({"textures/unused" + std::to_string(i) + ".png", "x"});
  struct Case {
    const char* what;
    std::string archive;
    ErrorCode code;
    const char* words;
  };
  const std::vector<Case> cases = {
      {"../ entry", make_archive(ArchiveFormat::zip, with({"../escape.bin", "x"})), ErrorCode::invalid_argument,
       "'../escape.bin'"},
      {"absolute entry", make_archive(ArchiveFormat::zip, with({"/tmp/escape.bin", "x"})), ErrorCode::invalid_argument,
       "absolute"},
      {"symlink entry", make_archive(ArchiveFormat::zip, with({"textures/link.png", "", Kind::symlink, "/etc/passwd"})),
       ErrorCode::invalid_argument, "symbolic link"},
      {"hard link entry", make_archive(ArchiveFormat::tar, with({"textures/hard.png", "", Kind::hardlink, "/etc/passwd"})),
       ErrorCode::invalid_argument, "hard link"},
      {"zip bomb", make_archive(ArchiveFormat::zip, with({"scene.bin.bak", std::string(32 << 20, '\0')})),
       ErrorCode::payload_too_large, "decompressed"},
      {"too many entries", make_archive(ArchiveFormat::zip, many), ErrorCode::payload_too_large, "entries"},
      {"two scenes", make_archive(ArchiveFormat::zip, with({"copy/scene.gltf", folder[0].second})),
       ErrorCode::invalid_argument, "2 scene files"},
      {"no scene", make_archive(ArchiveFormat::zip, {{"scene.bin", folder[1].second}}), ErrorCode::invalid_argument,
       "no scene file"},
  };
  for (const Case& c : cases) {
    const ApiError error = api_error_of([&] { backend.upload_scene({{"upload.zip", c.archive}}); });
    EXPECT_EQ(error.code(), c.code) << c.what << ": " << error.what();
    EXPECT_NE(std::string(error.what()).find(c.words), std::string::npos) << c.what << ": " << error.what();
  }
  const ApiError not_alone = api_error_of([&] {
    backend.upload_scene({{"a.zip", make_archive(ArchiveFormat::zip, as_entries(folder))}, {"b.bin", "x"}});
  });
  EXPECT_EQ(not_alone.field(), "a.zip") << not_alone.what();
  EXPECT_EQ(backend.list_scenes().size(), 1u);
  EXPECT_TRUE(std::filesystem::is_empty(std::filesystem::path(data.path()) / "uploads"));
}

TEST(BackendSceneLayouts, MissingTextureIsAWarningAndAMissingBufferARefusal) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::vector<FolderFile> folder =
      make_exporter_folder({"textures/base.png", "textures/normal.png"}, {"textures/normal.png"});
  const UploadResult result = backend.upload_scene(as_upload(folder));
  EXPECT_TRUE(result.created);
  EXPECT_EQ(result.scene.textures(), 1u);
  EXPECT_TRUE(has_warning_with(result.scene, "textures/normal.png")) << all_warnings(result.scene);

  std::vector<UploadedFile> without_bin = as_upload(make_exporter_folder());
  without_bin.erase(without_bin.begin() + 1);  // scene.bin
  const ApiError error = api_error_of([&] { backend.upload_scene(without_bin); });
  EXPECT_EQ(error.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(error.field(), "buffers[0].uri");
  EXPECT_NE(std::string(error.what()).find("'scene.bin'"), std::string::npos) << error.what();
}

TEST(BackendSceneLayouts, AMissingTextureIsNotReadFromTheServersWorkingFolder) {
  // tinygltf would look for a file beside the glTF and then in the process's working folder.
  const std::string probe = "dacrt-cwd-probe-" + std::to_string(getpid()) + ".png";
  { std::ofstream(probe, std::ios::binary) << make_test_png(8, 8); }
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const UploadResult result = backend.upload_scene(as_upload(make_exporter_folder({probe}, {probe})));
  std::filesystem::remove(probe);
  EXPECT_EQ(result.scene.textures(), 0u) << all_warnings(result.scene);
  EXPECT_TRUE(has_warning_with(result.scene, probe)) << all_warnings(result.scene);
}

TEST(BackendSceneLayouts, NamesComeFromTheClientOrTheFiles) {
  TemporaryFolder data;
  std::string lantern_id;
  {
    Backend backend(test_config(data.path()));
    EXPECT_EQ(backend.upload_scene({{"boxes.glb", make_test_glb()}}, "Two boxes").scene.name(), "Two boxes");
    const UploadResult folder = backend.upload_scene(as_upload(make_exporter_folder(), "Lantern/"));
    EXPECT_EQ(folder.scene.name(), "Lantern");
    EXPECT_EQ(folder.scene.file(), "Lantern/scene.gltf");
    lantern_id = folder.scene.id();
    // The same content under another name is the stored scene, as it was first named.
    EXPECT_EQ(backend.upload_scene(as_upload(make_exporter_folder(), "Lantern/"), "Other").scene.name(), "Lantern");
    for (const std::string& bad : {std::string("tab\there"), std::string(129, 'n'), std::string(" padded")}) {
      std::string bin;
      const ApiError error = api_error_of(
          [&] { backend.upload_scene({{"s.gltf", make_test_gltf("s.bin", &bin)}, {"s.bin", bin}}, bad); });
      EXPECT_EQ(error.code(), ErrorCode::invalid_argument);
      EXPECT_EQ(error.field(), "name") << error.what();
    }
  }
  // A restart reads the names back, and renders from the stored file in its folder.
  ServiceConfig config = uncached_test_config(data.path());
  Backend restarted(config);
  EXPECT_EQ(restarted.get_scene(lantern_id).name(), "Lantern");
  const v1::Job job = wait_until_final(restarted, restarted.submit_job(tiny_job(lantern_id)).job.id());
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
}

TEST(BackendSceneLayouts, TexturesOverTheLimitsAreIgnoredFromTheirHeader) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_texture_pixels = int64_t(1) << 20;
  config.limits.max_texture_bytes = uint64_t(1) << 20;  // 65536 decoded pixels
  Backend backend(config);
  // 12000 x 12000 declared: 2.3 GB decoded, under the readers' own limit (2^28 pixels); the data is 8 x 8's.
  std::vector<FolderFile> folder = make_exporter_folder({"textures/huge.png"});
  folder[2].second = png_declaring(folder[2].second, 12000, 12000);
  const UploadResult huge = backend.upload_scene(as_upload(folder));
  EXPECT_EQ(huge.scene.textures(), 0u);
  EXPECT_TRUE(has_warning_with(huge.scene, "declared size 12000x12000 is over the limit of 1048576 pixels per texture"))
      << all_warnings(huge.scene);

  // Two textures of about 200 x 200 (640 KB each decoded): the second passes the 1 MiB budget.
  std::vector<FolderFile> two = make_exporter_folder({"textures/a.png", "textures/b.png"});
  two[2].second = make_test_png(200, 200);
  two[3].second = make_test_png(201, 200);
  const UploadResult budget = backend.upload_scene(as_upload(two));
  EXPECT_EQ(budget.scene.textures(), 1u) << all_warnings(budget.scene);
  EXPECT_TRUE(has_warning_with(budget.scene, "decoded-texture budget of 1 MiB")) << all_warnings(budget.scene);
}

}  // namespace
}  // namespace dacrt::server::testing
