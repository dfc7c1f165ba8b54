// GET /v1/jobs/{id}/events: server-sent events that follow a job from the queue to its end, with progress that
// moves and never goes back, and that end after the final state.
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

struct ServerSentEvent {
  std::string id, event, data;
};

/// Splits a text/event-stream into its events (comment lines, ": ...", are dropped; "retry:" is not an event).
std::vector<ServerSentEvent> parse_events(const std::string& stream, size_t* comment_lines = nullptr) {
  std::vector<ServerSentEvent> events;
  ServerSentEvent current;
  bool any_field = false;
  size_t start = 0;
  while (start < stream.size()) {
    size_t end = stream.find('\n', start);
    if (end == std::string::npos) end = stream.size();
    const std::string line = stream.substr(start, end - start);
    start = end + 1;
    if (line.empty()) {
      if (any_field && !current.data.empty()) events.push_back(current);
      current = {};
      any_field = false;
    } else if (line.starts_with(":")) {
      if (comment_lines) ++*comment_lines;
    } else {
      const size_t colon = line.find(": ");
      const std::string name = line.substr(0, colon), value = colon == std::string::npos ? "" : line.substr(colon + 2);
      any_field = true;
      if (name == "id") current.id = value;
      if (name == "event") current.event = value;
      if (name == "data") current.data += value;
    }
  }
  return events;
}

class HttpJobEvents : public ::testing::Test {
 protected:
  void SetUp() override { server_ = std::make_unique<ServerProcess>(folder_.path() + "/data", std::vector<std::string>{"--workers", "1"}); }
  void TearDown() override {
    if (HasFailure()) std::cerr << "server output:\n" << server_->output();
  }
  TemporaryFolder folder_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(HttpJobEvents, FollowAQueuedJobThroughItsProgressToSuccess) {
  HttpTestClient http(server_->http_port());
  // With one worker, the watched job waits behind the first one: its stream must start in the queue.
  const Json ahead = submit_job(http, {{"sceneId", "cornell"}, {"width", 64}, {"height", 64}, {"spp", 64}});
  const Json watched =
      submit_job(http, {{"sceneId", "cornell"}, {"width", 64}, {"height", 64}, {"spp", 32}, {"bounces", 4}});
  ASSERT_TRUE(ahead.is_object() && watched.is_object());
  const std::string id = watched["id"];

  std::string stream;
  const HttpReply reply = http.get_streaming("/v1/jobs/" + id + "/events", [&](const char* data, size_t length) {
    stream.append(data, length);
    return true;
  });
  // Get returns only when the server ends the stream, which it does after the final state.
  ASSERT_EQ(reply.status, 200) << reply;
  EXPECT_EQ(reply.header("Content-Type"), "text/event-stream");
  const std::vector<ServerSentEvent> events = parse_events(stream);
  ASSERT_GE(events.size(), 3u) << stream.substr(0, 2000);

  std::vector<Json> jobs;
  for (const ServerSentEvent& event : events) {
    EXPECT_EQ(event.event, "job");
    jobs.push_back(Json::parse(event.data, nullptr, false));
    ASSERT_TRUE(jobs.back().is_object()) << event.data;
    EXPECT_EQ(jobs.back()["id"], id);
  }
  EXPECT_EQ(jobs.front()["state"], "JOB_STATE_QUEUED");
  EXPECT_EQ(jobs.back()["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(jobs.back()["progress"]["fraction"], 1.0);
  // Progress moves: some event between the first and the last shows a fraction strictly inside (0, 1), and
  // within the run fractions never go back. Event ids (job versions) increase.
  bool saw_partial = false;
  double last_fraction = 0;
  long long last_version = -1;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const double fraction = jobs[i]["progress"]["fraction"];
    if (fraction > 0 && fraction < 1) saw_partial = true;
    EXPECT_GE(fraction, last_fraction) << "event " << i;
    last_fraction = fraction;
    const long long version = std::stoll(events[i].id);
    EXPECT_GT(version, last_version) << "event " << i;
    last_version = version;
  }
  EXPECT_TRUE(saw_partial) << stream.substr(0, 3000);
  std::set<std::string> phases;
  for (const Json& job : jobs) phases.insert(job["progress"]["phase"]);
  EXPECT_TRUE(phases.count("queued") && phases.count("done")) << stream.substr(0, 3000);
  EXPECT_GE(phases.size(), 3u);  // and something in between (load, build, trace, shade, write)
  wait_until_final(http, ahead["id"]);
}

TEST_F(HttpJobEvents, FinishedJobGivesOneEventAndTheStreamEnds) {
  HttpTestClient http(server_->http_port());
  const Json job = submit_job(http, tiny_job());
  ASSERT_TRUE(job.is_object());
  ASSERT_EQ(wait_until_final(http, job["id"])["state"], "JOB_STATE_SUCCEEDED");
  std::string stream;
  const HttpReply reply =
      http.get_streaming("/v1/jobs/" + job["id"].get<std::string>() + "/events", [&](const char* data, size_t n) {
        stream.append(data, n);
        return true;
      });
  ASSERT_EQ(reply.status, 200) << reply;
  const std::vector<ServerSentEvent> events = parse_events(stream);
  ASSERT_EQ(events.size(), 1u) << stream;
  EXPECT_EQ(Json::parse(events[0].data)["state"], "JOB_STATE_SUCCEEDED");
}

TEST_F(HttpJobEvents, CancelledJobEndsItsStreamWithTheCancelledState) {
  HttpTestClient http(server_->http_port());
  const Json job = submit_job(http, {{"sceneId", "cornell"}, {"width", 512}, {"height", 512}, {"spp", 512}});
  ASSERT_TRUE(job.is_object());
  const std::string id = job["id"];
  std::thread canceller([&] {
    HttpTestClient other(server_->http_port());
    // Cancel once the render has started, so that the stream sees it run first.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline &&
           other.get("/v1/jobs/" + id).json().value("state", "") != "JOB_STATE_RUNNING") {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    other.del("/v1/jobs/" + id);
  });
  std::string stream;
  const HttpReply reply = http.get_streaming("/v1/jobs/" + id + "/events", [&](const char* data, size_t n) {
    stream.append(data, n);
    return true;
  });
  canceller.join();
  ASSERT_EQ(reply.status, 200) << reply;
  const std::vector<ServerSentEvent> events = parse_events(stream);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(Json::parse(events.back().data)["state"], "JOB_STATE_CANCELLED") << stream.substr(0, 2000);
}

TEST_F(HttpJobEvents, UnknownJobIs404BeforeAnyStream) {
  HttpTestClient http(server_->http_port());
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + std::string(32, 'f') + "/events"), 404, "not_found"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/nope/events"), 404, "not_found"));
}

}  // namespace
}  // namespace dacrt::server::http_testing
