// Durable writes leave the new content and nothing else; failures name the file; leftovers are recognised.

#include <gtest/gtest.h>

#include <filesystem>

#include "server/core/api_error.h"
#include "server/core/durable_file.h"
#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

namespace fs = std::filesystem;

TEST(DurableFile, WritesAndReplacesWithoutLeftovers) {
  TemporaryFolder folder;
  const fs::path path = fs::path(folder.path()) / "record.json";
  write_file_durably(path, "first");
  EXPECT_EQ(read_whole_file(path), "first");
  write_file_durably(path, std::string("sec\0ond", 7));
  EXPECT_EQ(read_whole_file(path), std::string("sec\0ond", 7));
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder.path())) {
    ++files;
    EXPECT_FALSE(is_temporary_name(entry.path().filename().string()));
  }
  EXPECT_EQ(files, 1u);
}

TEST(DurableFile, FailureNamesTheFile) {
  TemporaryFolder folder;
  const fs::path path = fs::path(folder.path()) / "missing-folder" / "x.json";
  const ApiError error = api_error_of([&] { write_file_durably(path, "x"); });
  EXPECT_EQ(error.code(), ErrorCode::internal);
  EXPECT_NE(std::string(error.what()).find("x.json"), std::string::npos) << error.what();
  EXPECT_EQ(api_error_of([&] { read_whole_file(path); }).code(), ErrorCode::internal);
}

TEST(DurableFile, TemporariesAreRecognisedAndRemoved) {
  TemporaryFolder folder;
  const fs::path root(folder.path());
  for (const char* name : {"job.json.tmp-0011223344556677", "image.exr.tmp-abc", "job.json", "preview.png"}) {
    write_file_durably(root / name, "x");
  }
  EXPECT_TRUE(is_temporary_name("image.exr.tmp-abc"));
  EXPECT_FALSE(is_temporary_name("image.exr"));
  EXPECT_EQ(remove_temporary_files(root), 2);
  EXPECT_TRUE(fs::exists(root / "job.json"));
  EXPECT_TRUE(fs::exists(root / "preview.png"));
  EXPECT_FALSE(fs::exists(root / "image.exr.tmp-abc"));
}

}  // namespace
}  // namespace dacrt::server::testing
