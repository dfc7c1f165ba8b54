// The job API a render-farm user expects, over HTTP against the real dacrt-server: DELETE of a finished job (204,
// gone with its files) and of an unfinished one (refused: cancel it first), POST :cancel and :requeue, names and
// labels with the ?name= and ?label= filters, cursor paging, and issue 10's fuzzer findings: defaults within the
// server's limits (a server of its own with --max-bounces 2), null refused, a camera with both index and pose,
// 405 for QUERY and TRACE.
#include <set>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/http/shared_server_test.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

class HttpJobManagement : public SharedServerTest<HttpJobManagement> {
 public:
  static std::vector<std::string> server_arguments() { return {"--workers", "1"}; }

 protected:
  std::string job_path(const Json& job) { return "/v1/jobs/" + job["id"].get<std::string>(); }
};

TEST_F(HttpJobManagement, DeleteOfAFinishedJobRemovesItAndItsFiles) {
  HttpTestClient http = client();
  const Json job = submit_job(http, tiny_job());
  ASSERT_TRUE(job.is_object());
  ASSERT_EQ(wait_until_final(http, job["id"])["state"], "JOB_STATE_SUCCEEDED");
  ASSERT_EQ(http.get(job_path(job) + "/image.exr").status, 200);
  const HttpReply deleted = http.del(job_path(job));
  EXPECT_EQ(deleted.status, 204) << deleted;
  EXPECT_TRUE(deleted.body.empty());
  EXPECT_TRUE(is_error(http.get(job_path(job)), 404, "not_found"));
  EXPECT_TRUE(is_error(http.get(job_path(job) + "/image.exr"), 404, "not_found"));
  EXPECT_TRUE(is_error(http.del(job_path(job)), 404, "not_found"));
  const Json listed = http.get("/v1/jobs?pageSize=1000").json()["jobs"];
  ASSERT_TRUE(listed.is_array());
  for (const Json& other : listed) EXPECT_NE(other["id"], job["id"]);
}

TEST_F(HttpJobManagement, CancelIsAPostAndDeleteOfAnUnfinishedJobStillCancelsIt) {
  HttpTestClient http = client();
  const Json first = submit_job(http, long_job());
  const Json second = submit_job(http, long_job());  // queued behind it
  ASSERT_TRUE(first.is_object() && second.is_object());
  ASSERT_EQ(wait_until_started(http, first["id"])["state"], "JOB_STATE_RUNNING");

  const HttpReply cancelled = http.send("POST", job_path(first) + ":cancel");
  ASSERT_EQ(cancelled.status, 200) << cancelled;
  EXPECT_EQ(cancelled.json()["state"], "JOB_STATE_CANCELLING");
  // DELETE removes only a finished job: a queued one is refused (409) and stays as it was.
  EXPECT_TRUE(is_error(http.del(job_path(second)), 409, "failed_precondition"));
  EXPECT_EQ(http.get(job_path(second)).json()["state"], "JOB_STATE_QUEUED");
  ASSERT_EQ(http.send("POST", job_path(second) + ":cancel").json()["state"], "JOB_STATE_CANCELLED");
  EXPECT_EQ(wait_until_final(http, first["id"])["state"], "JOB_STATE_CANCELLED");
  EXPECT_TRUE(is_error(http.send("POST", job_path(first) + ":cancel"), 409, "conflict"));
  // Cancelled is finished: now DELETE removes it.
  EXPECT_EQ(http.del(job_path(second)).status, 204);
  // The custom methods are POST only, with no body.
  const HttpReply get_cancel = http.get(job_path(first) + ":cancel");
  EXPECT_TRUE(is_error(get_cancel, 405, "method_not_allowed"));
  EXPECT_EQ(get_cancel.header("Allow"), "POST");
  EXPECT_TRUE(is_error(http.post(job_path(first) + ":cancel", "{}", "application/json"), 400, "invalid_argument"));
  EXPECT_TRUE(is_error(http.send("POST", "/v1/jobs/nope:cancel"), 404, "not_found"));
}

TEST_F(HttpJobManagement, RequeueOfACancelledJobQueuesItAgainWithItsHistory) {
  HttpTestClient http = client();
  const Json running = submit_job(http, long_job());
  const Json job = submit_job(http, tiny_job());
  ASSERT_TRUE(running.is_object() && job.is_object());
  ASSERT_EQ(http.send("POST", job_path(job) + ":cancel").json()["state"], "JOB_STATE_CANCELLED");

  const HttpReply requeued = http.send("POST", job_path(job) + ":requeue");
  ASSERT_EQ(requeued.status, 200) << requeued;
  const Json answer = requeued.json();
  EXPECT_EQ(answer["state"], "JOB_STATE_QUEUED");
  ASSERT_EQ(answer["history"].size(), 3u);
  EXPECT_EQ(answer["history"][1]["state"], "JOB_STATE_CANCELLED");
  EXPECT_EQ(answer["history"][2]["reason"], "requeued by the client");
  EXPECT_FALSE(answer["queuedAt"].get<std::string>().empty());
  const HttpReply again = http.send("POST", job_path(job) + ":requeue");
  EXPECT_TRUE(is_error(again, 409, "failed_precondition", "id"));
  EXPECT_NE(again.json()["error"]["message"].get<std::string>().find("queued"), std::string::npos) << again;

  http.send("POST", job_path(running) + ":cancel");
  EXPECT_EQ(wait_until_final(http, job["id"])["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_TRUE(is_error(http.send("POST", job_path(job) + ":requeue"), 409, "failed_precondition"));
  EXPECT_TRUE(is_error(http.send("POST", "/v1/jobs/" + std::string(32, '0') + ":requeue"), 404, "not_found"));
}

TEST_F(HttpJobManagement, NamesAndLabelsAreFilteredOn) {
  HttpTestClient http = client();
  Json spec = tiny_job();
  spec["name"] = "turntable";
  spec["labels"] = {{"show", "tide"}, {"seq", "010"}};
  const Json a = submit_job(http, spec);
  spec["labels"]["seq"] = "020";
  const Json b = submit_job(http, spec);
  spec["name"] = "lookdev";
  const Json c = submit_job(http, spec);
  ASSERT_TRUE(a.is_object() && b.is_object() && c.is_object());
  EXPECT_EQ(a["spec"]["name"], "turntable");
  EXPECT_EQ(a["spec"]["labels"], Json({{"show", "tide"}, {"seq", "010"}}));
  EXPECT_EQ(a["spec"]["priority"], 0);

  const auto ids = [&](const std::string& query) {
    const HttpReply reply = http.get("/v1/jobs?" + query);
    EXPECT_EQ(reply.status, 200) << query << ": " << reply;
    std::set<std::string> found;
    const Json jobs = reply.json()["jobs"];  // a copy: a range over a member of a temporary would dangle
    for (const Json& job : jobs) found.insert(job["id"]);
    return found;
  };
  const std::string ia = a["id"], ib = b["id"], ic = c["id"];
  EXPECT_EQ(ids("label=show=tide"), (std::set{ia, ib, ic}));
  EXPECT_EQ(ids("label=show%3Dtide"), (std::set{ia, ib, ic}));  // as URL encoders write the inner '='
  EXPECT_EQ(ids("label=seq%3D010&name=turn%74able"), std::set{ia});
  EXPECT_EQ(ids("label=show=tide&label=seq=020"), (std::set{ib, ic}));
  EXPECT_EQ(ids("label=seq=020&name=lookdev"), std::set{ic});
  EXPECT_EQ(ids("name=turntable"), (std::set{ia, ib}));
  EXPECT_EQ(ids("label=show=reef"), std::set<std::string>{});
  EXPECT_EQ(ids("label=show=tide&label=show=tide&name=turntable&label=seq=010"), std::set{ia});

  EXPECT_TRUE(is_error(http.get("/v1/jobs?label=show"), 400, "invalid_argument", "label"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs?label=Show=tide"), 400, "invalid_argument", "label"));
  EXPECT_EQ(ids("label=show=a&label=show=b"), std::set<std::string>{});  // a job has one value a key
  EXPECT_EQ(ids("label=show=tide&label=show=reef"), std::set<std::string>{});
  EXPECT_TRUE(is_error(http.get("/v1/jobs?name=a&name=b"), 400, "invalid_argument", "name"));
  spec["labels"] = {{"Bad Key", "x"}};
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", spec), 400, "invalid_argument", "labels"));
  spec["labels"] = {{"show", 7}};
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", spec), 400, "invalid_argument", "labels"));
  spec["labels"] = Json::array();
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", spec), 400, "invalid_argument", "labels"));
  for (const Json& job : {a, b, c}) wait_until_final(http, job["id"]);
}

TEST_F(HttpJobManagement, PagesListEveryJobOnceWhileJobsAreSubmitted) {
  HttpTestClient http = client();
  std::set<std::string> before;
  const Json existing = http.get("/v1/jobs?pageSize=1000").json()["jobs"];
  for (const Json& job : existing) before.insert(job["id"]);
  for (int i = 0; i < 7; ++i) {
    Json spec = tiny_job();
    spec["labels"] = {{"batch", "paging"}};
    before.insert(submit_job(http, spec)["id"].get<std::string>());
  }
  std::vector<std::string> listed;
  std::string query = "pageSize=3";
  for (int pages = 0;; ++pages) {
    ASSERT_LT(pages, 100) << "the pages do not end";
    const HttpReply reply = http.get("/v1/jobs?" + query);
    ASSERT_EQ(reply.status, 200) << reply;
    const Json page = reply.json();
    ASSERT_LE(page["jobs"].size(), 3u);
    for (const Json& job : page["jobs"]) listed.push_back(job["id"]);
    const std::string token = page["nextPageToken"];
    if (token.empty()) break;
    submit_job(http, tiny_job());  // newer than every job listed: never on a later page
    query = "pageSize=3&pageToken=" + token;
  }
  const std::set<std::string> unique(listed.begin(), listed.end());
  EXPECT_EQ(unique.size(), listed.size()) << "a job was listed twice";
  EXPECT_EQ(unique, before);
  // A filter and the pages together; the default page is 50 jobs.
  const Json filtered = http.get("/v1/jobs?label=batch=paging&pageSize=5").json();
  EXPECT_EQ(filtered["jobs"].size(), 5u);
  const std::string token = filtered["nextPageToken"];
  const Json rest = http.get("/v1/jobs?label=batch=paging&pageToken=" + token).json();
  EXPECT_EQ(rest["jobs"].size(), 2u);
  EXPECT_EQ(rest["nextPageToken"], "");

  for (const std::string& query : {std::string("pageToken=abc"), std::string("pageToken=zz"), std::string("pageToken=00")}) {
    EXPECT_TRUE(is_error(http.get("/v1/jobs?" + query), 400, "invalid_argument", "pageToken")) << query;
  }
  for (const std::string& query : {std::string("pageSize=1001"), std::string("pageSize=-1"), std::string("pageSize=x")}) {
    EXPECT_TRUE(is_error(http.get("/v1/jobs?" + query), 400, "invalid_argument", "pageSize")) << query;
  }
  // limit, pageSize's former name: used alone, ignored beside pageSize.
  EXPECT_EQ(http.get("/v1/jobs?limit=2").json()["jobs"].size(), 2u);
  EXPECT_EQ(http.get("/v1/jobs?pageSize=3&limit=2").json()["jobs"].size(), 3u);
  for (const std::string& id : before) wait_until_final(http, id);
}

TEST(HttpJobDefaults, DefaultsObeyTheServersLimitsAndMethodsSayTheSame) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data", {"--max-bounces", "2"});
  HttpTestClient http(server.http_port());
  const Json job = submit_job(http, {{"sceneId", "cornell"}, {"width", 8}, {"height", 8}, {"spp", 1}});
  ASSERT_TRUE(job.is_object());
  EXPECT_EQ(job["spec"]["bounces"], 2);
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", {{"sceneId", "cornell"}, {"bounces", 4}}), 400, "invalid_argument",
                       "bounces"));
  const Json methods = http.get("/v1/methods").json()["methods"];
  ASSERT_EQ(methods.size(), 3u);
  for (const Json& method : methods) {
    int seen = 0;
    for (const Json& parameter : method["parameters"]) {
      if (parameter["name"] != "bounces") continue;
      ++seen;
      EXPECT_EQ(parameter["defaultValue"], "2");
      EXPECT_EQ(parameter["maximum"], "2");
    }
    EXPECT_EQ(seen, 1);
  }
  wait_until_final(http, job["id"]);
}

TEST_F(HttpJobManagement, NullIsRefusedAsNoFieldIsNullable) {
  HttpTestClient http = client();
  for (const char* field : {"bounces", "width", "method", "camera", "environment", "seed", "labels", "name"}) {
    Json spec = tiny_job();
    spec[field] = nullptr;
    const HttpReply reply = http.post_json("/v1/jobs", spec);
    EXPECT_TRUE(is_error(reply, 400, "invalid_argument", field)) << field;
  }
  Json spec = tiny_job();
  spec["environment"] = {{"radiance", {{"x", nullptr}}}};
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", spec), 400, "invalid_argument", "environment.radiance.x"));
}

TEST_F(HttpJobManagement, CameraWithBothIndexAndPoseIsRefusedInTheApisWords) {
  HttpTestClient http = client();
  Json spec = tiny_job();
  spec["camera"] = {{"index", 0}, {"pose", {{"eye", {{"z", 3}}}}}};
  const HttpReply reply = http.post_json("/v1/jobs", spec);
  ASSERT_TRUE(is_error(reply, 400, "invalid_argument", "camera"));
  const std::string message = reply.json()["error"]["message"];
  EXPECT_EQ(message, "camera: give index or pose, not both");
  EXPECT_EQ(message.find("oneof"), std::string::npos);
}

TEST_F(HttpJobManagement, UnknownAndUnallowedMethodsOnHealthzAre405WithAllow) {
  for (const char* method : {"QUERY", "TRACE", "FOO"}) {
    const HttpReply reply =
        raw_request(server_->http_port(), std::string(method) + " /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
    EXPECT_TRUE(is_error(reply, 405, "method_not_allowed", "")) << method << ": " << reply;
    EXPECT_EQ(reply.header("Allow"), "GET") << method;
  }
  const HttpReply query = raw_request(server_->http_port(), "QUERY /v1/jobs?pageSize=1 HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_TRUE(is_error(query, 405, "method_not_allowed", "")) << query;
  EXPECT_EQ(query.header("Allow"), "POST, GET");
  EXPECT_EQ(client().get("/healthz").status, 200);
}

}  // namespace
}  // namespace dacrt::server::http_testing
