// referenceJobId over HTTP: the field in the JSON of a job and in its statistics (psnrDb "Infinity" for identical
// images, as proto3 JSON writes it), and refusals that name it.
#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpReferenceJob, ErrorAgainstTheReferenceAndRefusalsNamingTheField) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  Json ours = tiny_job();
  ours["method"] = "ours";
  const std::string reference = submit_job(http, ours)["id"];
  ASSERT_EQ(wait_until_final(http, reference)["state"], "JOB_STATE_SUCCEEDED");

  Json afra = tiny_job();
  afra["method"] = "afra";
  afra["referenceJobId"] = reference;
  const Json submitted = submit_job(http, afra);
  EXPECT_EQ(submitted["spec"]["referenceJobId"], reference);
  const Json job = wait_until_final(http, submitted["id"]);
  ASSERT_EQ(job["state"], "JOB_STATE_SUCCEEDED") << job.dump();
  // afra and ours give the same image: no error, and an infinite PSNR ("Infinity" in proto3 JSON).
  EXPECT_EQ(job["statistics"]["vsReference"],
            Json({{"jobId", reference}, {"rmse", 0}, {"relativeMse", 0}, {"psnrDb", "Infinity"}}));
  const Json report = http.get("/v1/jobs/" + job["id"].get<std::string>() + "/stats.json").json();
  EXPECT_EQ(report["reference"]["rmse"], 0);

  Json other_size = tiny_job();
  other_size["width"] = 16;
  other_size["referenceJobId"] = reference;
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", other_size), 400, "invalid_argument", "referenceJobId"));
  Json unknown = tiny_job();
  unknown["referenceJobId"] = std::string(32, 'f');
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", unknown), 400, "invalid_argument", "referenceJobId"));
  unknown["referenceJobId"] = 5;
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", unknown), 400, "invalid_argument", "referenceJobId"));
}

}  // namespace
}  // namespace dacrt::server::http_testing
