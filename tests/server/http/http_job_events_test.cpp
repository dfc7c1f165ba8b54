// GET /v1/jobs/{id}/events: server-sent events that follow a job from the queue to its end, with progress that
// moves and never goes back, and that end after the final state (CANCELLING is not one: the stream goes on to
// CANCELLED). A job that must still be queued or running when a test acts waits behind, or is, long_job(), which
// never ends by itself; the tests act on the events they receive, never after a time.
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

std::vector<Json> jobs_of(const std::vector<ServerSentEvent>& events) {
  std::vector<Json> jobs;
  for (const ServerSentEvent& event : events) jobs.push_back(Json::parse(event.data, nullptr, false));
  return jobs;
}

TEST_F(HttpJobEvents, FollowAQueuedJobThroughItsProgressToSuccess) {
  HttpTestClient http(server_->http_port());
  // With one worker, the watched job waits behind one that never ends by itself: its stream starts in the queue.
  const Json ahead = submit_job(http, long_job());
  const Json watched =
      submit_job(http, {{"sceneId", "cornell"}, {"width", 64}, {"height", 64}, {"spp", 32}, {"bounces", 4}});
  ASSERT_TRUE(ahead.is_object() && watched.is_object());
  const std::string id = watched["id"];

  std::string stream;
  HttpReply cancelled_ahead;
  const HttpReply reply = http.get_streaming("/v1/jobs/" + id + "/events", [&](const char* data, size_t length) {
    // The first event is written once the stream is set up; then the job ahead goes, and the watched one runs.
    if (stream.empty()) cancelled_ahead = HttpTestClient(server_->http_port()).send("POST", "/v1/jobs/" + ahead["id"].get<std::string>() + ":cancel");
    stream.append(data, length);
    return true;
  });
  // Get returns only when the server ends the stream, which it does after the final state.
  ASSERT_EQ(reply.status, 200) << reply;
  EXPECT_EQ(cancelled_ahead.status, 200) << cancelled_ahead;
  EXPECT_EQ(reply.header("Content-Type"), "text/event-stream");
  const std::vector<ServerSentEvent> events = parse_events(stream);
  ASSERT_GE(events.size(), 2u) << stream.substr(0, 2000);

  const std::vector<Json> jobs = jobs_of(events);
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].event, "job");
    ASSERT_TRUE(jobs[i].is_object()) << events[i].data;
    EXPECT_EQ(jobs[i]["id"], id);
  }
  EXPECT_EQ(jobs.front()["state"], "JOB_STATE_QUEUED");
  EXPECT_EQ(jobs.front()["progress"]["phase"], "queued");
  EXPECT_EQ(jobs.back()["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(jobs.back()["progress"]["fraction"], 1.0);
  EXPECT_EQ(jobs.back()["progress"]["phase"], "done");
  // Within the run fractions never go back, event ids (job versions) increase, and only the last is final.
  double last_fraction = 0;
  long long last_version = -1;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const double fraction = jobs[i]["progress"]["fraction"];
    EXPECT_GE(fraction, last_fraction) << "event " << i;
    last_fraction = fraction;
    const long long version = std::stoll(events[i].id);
    EXPECT_GT(version, last_version) << "event " << i;
    last_version = version;
    if (i + 1 < jobs.size()) {
      EXPECT_FALSE(is_final_state(jobs[i]["state"])) << "event " << i;
    }
  }
  EXPECT_EQ(wait_until_final(http, ahead["id"])["state"], "JOB_STATE_CANCELLED");
}

TEST_F(HttpJobEvents, ProgressOfARunningJobMovesAndNeverGoesBack) {
  HttpTestClient http(server_->http_port());
  const Json job = submit_job(http, long_job());  // renders on until cancelled: its progress is there to be seen
  ASSERT_TRUE(job.is_object());
  const std::string id = job["id"];
  std::string stream;
  std::set<std::string> running_phases;
  bool saw_partial = false;
  const HttpReply reply = http.get_streaming("/v1/jobs/" + id + "/events", [&](const char* data, size_t n) {
    stream.append(data, n);
    running_phases.clear();
    for (const Json& update : jobs_of(parse_events(stream))) {
      if (update.value("state", "") != "JOB_STATE_RUNNING") continue;
      running_phases.insert(update["progress"]["phase"].get<std::string>());
      const double fraction = update["progress"].value("fraction", 0.0);
      saw_partial |= fraction > 0 && fraction < 1;
    }
    return !(saw_partial && running_phases.size() >= 3);  // enough seen: close the stream
  });
  EXPECT_TRUE(saw_partial) << stream.substr(0, 3000);
  EXPECT_GE(running_phases.size(), 3u) << stream.substr(0, 3000);  // load, build, trace, shade, ...
  for (const std::string& phase : running_phases) {
    EXPECT_TRUE(phase == "load" || phase == "build" || phase == "trace" || phase == "shade") << phase;
  }
  double last_fraction = 0;
  for (const Json& update : jobs_of(parse_events(stream))) {
    const double fraction = update["progress"].value("fraction", 0.0);
    EXPECT_GE(fraction, last_fraction);
    last_fraction = fraction;
  }
  EXPECT_EQ(http.send("POST", "/v1/jobs/" + id + ":cancel").status, 200);
  EXPECT_EQ(wait_until_final(http, id)["state"], "JOB_STATE_CANCELLED");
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
  const Json job = submit_job(http, long_job());  // never ends by itself
  ASSERT_TRUE(job.is_object());
  const std::string id = job["id"];
  std::string stream;
  HttpReply cancel;
  const HttpReply reply = http.get_streaming("/v1/jobs/" + id + "/events", [&](const char* data, size_t n) {
    stream.append(data, n);
    // Cancel once the stream has shown the job running.
    if (cancel.status == 0) {
      for (const Json& update : jobs_of(parse_events(stream))) {
        if (update.value("state", "") != "JOB_STATE_RUNNING") continue;
        cancel = HttpTestClient(server_->http_port()).send("POST", "/v1/jobs/" + id + ":cancel");
        break;
      }
    }
    return true;
  });
  ASSERT_EQ(reply.status, 200) << reply;
  ASSERT_EQ(cancel.status, 200) << cancel;
  EXPECT_EQ(cancel.json()["state"], "JOB_STATE_CANCELLING");
  const std::vector<Json> jobs = jobs_of(parse_events(stream));
  ASSERT_FALSE(jobs.empty());
  const Json& last = jobs.back();
  EXPECT_EQ(last["state"], "JOB_STATE_CANCELLED") << stream.substr(0, 2000);
  ASSERT_GE(last["history"].size(), 2u);
  EXPECT_EQ(last["history"][last["history"].size() - 2]["state"], "JOB_STATE_CANCELLING");
  EXPECT_EQ(last["history"].back()["reason"], "cancelled by the client");
  // The stream went on past CANCELLING (not final) and ended right after CANCELLED; once cancelling, the job never
  // showed as running again.
  for (size_t i = 0; i + 1 < jobs.size(); ++i) {
    EXPECT_FALSE(is_final_state(jobs[i]["state"])) << "event " << i;
    if (jobs[i]["state"] == "JOB_STATE_CANCELLING") {
      EXPECT_NE(jobs[i + 1]["state"], "JOB_STATE_RUNNING") << "event " << i + 1;
    }
  }
}

TEST_F(HttpJobEvents, UnknownJobIs404BeforeAnyStream) {
  HttpTestClient http(server_->http_port());
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + std::string(32, 'f') + "/events"), 404, "not_found"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/nope/events"), 404, "not_found"));
}

}  // namespace
}  // namespace dacrt::server::http_testing
