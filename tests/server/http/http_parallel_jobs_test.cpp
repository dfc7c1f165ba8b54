// 20 jobs submitted at once over 20 connections: every one is accepted with its own id, every one finishes, and
// GET /v1/jobs lists exactly them (none lost, none duplicated).
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpParallelJobs, TwentySubmittedAtOnceAllFinishAndAreListedOnce) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data", {"--workers", "2", "--threads-per-job", "1"});
  constexpr int kJobs = 20;
  std::vector<std::string> ids(kJobs);
  std::vector<int> statuses(kJobs, 0);
  std::vector<std::string> errors(kJobs);
  std::vector<std::thread> clients;
  for (int i = 0; i < kJobs; ++i) {
    clients.emplace_back([&, i] {
      HttpTestClient http(server.http_port());
      Json spec = tiny_job();
      spec["seed"] = i + 1;  // distinct jobs: no two specs alike
      const HttpReply reply = http.post_json("/v1/jobs", spec);
      statuses[i] = reply.status;
      errors[i] = reply.error;
      if (reply.status == 202) ids[i] = reply.json()["id"];
    });
  }
  for (std::thread& t : clients) t.join();
  for (int i = 0; i < kJobs; ++i) ASSERT_EQ(statuses[i], 202) << "client " << i << ": " << errors[i] << "\n" << server.output();
  const std::set<std::string> unique(ids.begin(), ids.end());
  EXPECT_EQ(unique.size(), size_t(kJobs));

  HttpTestClient http(server.http_port());
  std::set<uint64_t> seeds;
  for (const std::string& id : ids) {
    const Json job = wait_until_final(http, id);
    EXPECT_EQ(job["state"], "JOB_STATE_SUCCEEDED") << job.dump();
    seeds.insert(std::stoull(job["spec"]["seed"].get<std::string>()));
  }
  EXPECT_EQ(seeds.size(), size_t(kJobs));  // each job kept its own spec
  const Json listed = http.get("/v1/jobs").json()["jobs"];
  std::multiset<std::string> listed_ids;
  for (const Json& job : listed) listed_ids.insert(job["id"]);
  EXPECT_EQ(listed_ids, std::multiset<std::string>(ids.begin(), ids.end()));
  EXPECT_EQ(http.get("/v1/jobs?state=succeeded").json()["jobs"].size(), size_t(kJobs));
}

}  // namespace
}  // namespace dacrt::server::http_testing
