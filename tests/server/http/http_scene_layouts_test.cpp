// Uploads of a model folder as exporters write it (scene.gltf, scene.bin, textures/) against the real
// dacrt-server: multipart parts whose file names keep their folders (what the README's curl command sends), the
// folder's zip and tar.gz as the body or as one part, names from ?name= and the form, a missing texture, a
// hostile archive and a zip bomb; and the id equal to the dacrt/sceneHash that dacrt-render writes for the folder.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/http/shared_server_test.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_archive.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ArchiveEntry;
using testing::ArchiveFormat;
using testing::FolderFile;
using testing::ServerProcess;
using testing::TemporaryFolder;

class HttpSceneLayouts : public SharedServerTest<HttpSceneLayouts> {
 public:
  static std::vector<std::string> server_arguments() { return {"--max-upload-mb", "1", "--max-upload-files", "40"}; }
};

httplib::MultipartFormDataItems as_parts(const std::vector<FolderFile>& folder) {
  httplib::MultipartFormDataItems parts;
  for (const auto& [path, bytes] : folder) parts.push_back({"file", bytes, path, "application/octet-stream"});
  return parts;
}

std::vector<ArchiveEntry> as_entries(const std::vector<FolderFile>& folder, const std::string& prefix) {
  std::vector<ArchiveEntry> entries;
  for (const auto& [path, bytes] : folder) entries.push_back({prefix + path, bytes});
  return entries;
}

bool warns_about(const Json& scene, const std::string& text) {
  for (const Json& warning : scene.value("warnings", Json::array())) {
    if (warning.get<std::string>().find(text) != std::string::npos) return true;
  }
  return false;
}

TEST_F(HttpSceneLayouts, FolderWithItsSubFoldersIsTheSceneDacrtRenderHashes) {
  HttpTestClient http = client();
  const std::vector<FolderFile> folder = testing::make_exporter_folder();
  httplib::MultipartFormDataItems parts = as_parts(folder);
  parts.push_back({"name", "Damaged helmet", "", ""});
  const HttpReply reply = http.post_multipart("/v1/scenes", parts);
  ASSERT_EQ(reply.status, 201) << reply;
  const Json scene = reply.json();
  EXPECT_EQ(scene["name"], "Damaged helmet");
  EXPECT_EQ(scene["file"], "scene.gltf");
  EXPECT_EQ(scene["textures"], 1);
  const Json listed = http.get("/v1/scenes").json()["scenes"];
  EXPECT_TRUE(std::any_of(listed.begin(), listed.end(),
                          [&](const Json& s) { return s["id"] == scene["id"] && s["name"] == "Damaged helmet"; }));

  // dacrt-render on the same folder on disk writes the same hash into its EXR.
  TemporaryFolder disk;
  for (const auto& [path, bytes] : folder) {
    const std::filesystem::path file = std::filesystem::path(disk.path()) / path;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
  }
  const std::string exr = disk.path() + "/out.exr";
  const std::string command = std::string(DACRT_RENDER_EXE) + " '" + disk.path() +
                              "/scene.gltf' --width 8 --height 8 --spp 1 --bounces 1 --threads 1 --out '" + exr +
                              "' > '" + disk.path() + "/log' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::string hash;
  for (const auto& [key, value] : read_image_metadata(exr).strings) {
    if (key == "dacrt/sceneHash") hash = value;
  }
  EXPECT_EQ(hash, "sha256:" + scene["id"].get<std::string>());

  // The same files as parts without a filename, each named by its path (curl -F 'textures/a.png=<a.png'): the
  // same scene.
  httplib::MultipartFormDataItems named;
  for (const auto& [path, bytes] : folder) named.push_back({path, bytes, "", ""});
  const HttpReply again = http.post_multipart("/v1/scenes", named);
  ASSERT_EQ(again.status, 200) << again;  // already stored
  EXPECT_EQ(again.json()["id"], scene["id"]);
}

TEST_F(HttpSceneLayouts, ZipAndTarGzAsTheBodyOrAsOnePartAreTheSameScene) {
  HttpTestClient http = client();
  const std::vector<FolderFile> folder = testing::make_exporter_folder({"textures/lantern.png"});
  std::vector<ArchiveEntry> entries = as_entries(folder, "Lantern/");
  entries.push_back({"Lantern/license.txt", "CC0"});
  const std::string zip = testing::make_archive(ArchiveFormat::zip, entries);
  const HttpReply first = http.post("/v1/scenes", zip, "application/zip");
  ASSERT_EQ(first.status, 201) << first;
  const Json scene = first.json();
  EXPECT_EQ(scene["name"], "Lantern");  // no ?name=: the folder of the generic scene.gltf
  EXPECT_EQ(scene["file"], "Lantern/scene.gltf");
  EXPECT_TRUE(warns_about(scene, "Lantern/license.txt")) << scene.dump();

  const std::string tgz = testing::make_archive(ArchiveFormat::tar_gz, entries);
  for (const HttpReply& again :
       {http.post("/v1/scenes?name=lantern.tar.gz", tgz, "application/octet-stream"),
        http.post("/v1/scenes", tgz, "application/gzip"),
        http.post("/v1/scenes", testing::make_archive(ArchiveFormat::tar, entries), "application/x-tar"),
        http.post_multipart("/v1/scenes", {{"archive", zip, "Lantern.zip", "application/zip"}})}) {
    ASSERT_EQ(again.status, 200) << again;
    EXPECT_EQ(again.json()["id"], scene["id"]);
  }
  const HttpReply job = http.post_json("/v1/jobs", {{"sceneId", scene["id"]}, {"width", 8}, {"height", 8},
                                                    {"spp", 1}, {"bounces", 1}});
  EXPECT_EQ(job.status, 202) << job;
}

TEST_F(HttpSceneLayouts, MissingTextureIs201WithAWarning) {
  HttpTestClient http = client();
  const HttpReply reply = http.post_multipart(
      "/v1/scenes?name=half-textured",
      as_parts(testing::make_exporter_folder({"textures/albedo.png", "textures/normal.png"}, {"textures/normal.png"})));
  ASSERT_EQ(reply.status, 201) << reply;
  EXPECT_EQ(reply.json()["name"], "half-textured");
  EXPECT_EQ(reply.json()["textures"], 1);
  EXPECT_TRUE(warns_about(reply.json(), "textures/normal.png")) << reply;
}

TEST_F(HttpSceneLayouts, BadNamesAndHostileArchivesAreRefused) {
  HttpTestClient http = client();
  const std::vector<FolderFile> folder = testing::make_exporter_folder({"textures/refused.png"});
  httplib::MultipartFormDataItems both = as_parts(folder);
  both.push_back({"name", "form", "", ""});
  EXPECT_TRUE(is_error(http.post_multipart("/v1/scenes?name=query", both), 400, "invalid_argument", "name"));
  httplib::MultipartFormDataItems tab = as_parts(folder);
  tab.push_back({"name", "a\tb", "", ""});
  EXPECT_TRUE(is_error(http.post_multipart("/v1/scenes", tab), 400, "invalid_argument", "name"));

  std::vector<ArchiveEntry> escaping = as_entries(folder, "");
  escaping.push_back({"../../escape.sh", "#!/bin/sh"});
  const HttpReply escape = http.post("/v1/scenes", testing::make_archive(ArchiveFormat::zip, escaping),
                                     "application/zip");
  EXPECT_TRUE(is_error(escape, 400, "invalid_argument")) << escape;
  EXPECT_NE(escape.body.find("../../escape.sh"), std::string::npos) << escape;

  std::vector<ArchiveEntry> bomb = as_entries(folder, "");
  bomb.push_back({"padding.bin", std::string(16 << 20, '\0')});  // 16 MiB of zeros, about 16 KiB zipped
  EXPECT_TRUE(is_error(http.post("/v1/scenes", testing::make_archive(ArchiveFormat::zip, bomb), "application/zip"),
                       413, "payload_too_large"));
  std::vector<ArchiveEntry> many = as_entries(folder, "");
  for (int i = 0; i < 40; ++i) many.push_back({"extra/" + std::to_string(i), ""});
  EXPECT_TRUE(is_error(http.post("/v1/scenes", testing::make_archive(ArchiveFormat::tar, many), "application/x-tar"),
                       413, "payload_too_large"));
  for (const auto& scene : http.get("/v1/scenes").json()["scenes"]) EXPECT_NE(scene["name"], "refused.png");
}

/// The shell blocks of the README between its "upload examples" markers, one after the other.
std::string readme_upload_examples() {
  std::ifstream in(std::string(DACRT_SOURCE_DIR) + "/README.md");
  std::string line, script;
  bool inside = false, in_block = false;
  while (std::getline(in, line)) {
    if (line.starts_with("<!-- upload examples: begin")) inside = true;
    if (line.starts_with("<!-- upload examples: end")) break;
    if (!inside) continue;
    if (line == "```sh") {
      in_block = true;
    } else if (line == "```") {
      in_block = false;
      script += "echo\n";  // curl prints the body without a newline
    } else if (in_block) {
      script += line + "\n";
    }
  }
  return script;
}

TEST_F(HttpSceneLayouts, TheReadmesCurlCommandsUploadTheFolderAndItsZip) {
  const std::string script = readme_upload_examples();
  ASSERT_NE(script.find("curl"), std::string::npos) << "the README lost its upload examples";
  TemporaryFolder work;
  const std::vector<FolderFile> folder =
      testing::make_exporter_folder({"textures/helmet_albedo.png", "textures/helmet_emissive.png"});
  for (const auto& [path, bytes] : folder) {
    const std::filesystem::path file = std::filesystem::path(work.path()) / "DamagedHelmet" / path;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
  }
  std::ofstream(work.path() + "/DamagedHelmet.zip", std::ios::binary)
      << testing::make_archive(ArchiveFormat::zip, as_entries(folder, "DamagedHelmet/"));
  std::ofstream(work.path() + "/examples.sh") << script;
  const std::string command = "cd '" + work.path() + "' && DACRT=http://127.0.0.1:" +
                              std::to_string(server_->http_port()) + " bash -euo pipefail examples.sh > out 2> err";
  const int status = std::system(command.c_str());
  std::stringstream output, errors;
  output << std::ifstream(work.path() + "/out").rdbuf();
  errors << std::ifstream(work.path() + "/err").rdbuf();
  ASSERT_EQ(status, 0) << script << "\n" << output.str() << errors.str();
  // Two answers: the folder stored (201), then its zip, the same scene (200).
  std::vector<Json> answers;
  std::string text = output.str();
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("{")) answers.push_back(Json::parse(line));
  }
  ASSERT_EQ(answers.size(), 2u) << output.str();
  EXPECT_EQ(answers[0]["name"], "DamagedHelmet") << output.str();
  EXPECT_EQ(answers[0]["textures"], 2) << output.str();
  EXPECT_EQ(answers[1]["id"], answers[0]["id"]) << output.str();
}

}  // namespace
}  // namespace dacrt::server::http_testing
