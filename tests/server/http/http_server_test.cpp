// HttpServer in this process over a real Backend (cpp-httplib's ServerTest idea: listen on a thread, a real client,
// then stop and join), for what the dacrt-server binary cannot show quickly: an idle event stream gets keep-alive
// comments, stop() ends open event streams instead of waiting for their jobs, and a job held CANCELLING (its
// worker blocked in the scene load, StalledScene) shows on its event stream and in the cancel answers.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "server/core/backend.h"
#include "server/http/http_server.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/stalled_scene.h"

namespace dacrt::server::http_testing {
namespace {

v1::RenderJob cornell_job(int size, int spp) {
  v1::RenderJob job;
  job.set_scene_id("cornell");
  job.set_width(size);
  job.set_height(size);
  job.set_spp(spp);
  return job;
}

size_t count_of(const std::string& text, const std::string& part) {
  size_t count = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

TEST(HttpServerInProcess, IdleEventStreamGetsKeepAlivesAndStopEndsIt) {
  testing::TemporaryFolder folder;
  Backend backend(testing::test_config(folder.path() + "/data"));
  HttpServerOptions options;
  options.event_keepalive_interval = std::chrono::milliseconds(100);
  options.access_log = false;
  HttpServer server(backend, options);
  // The watched job waits behind one that never ends by itself: its stream has nothing to say.
  const SubmitResult running = backend.submit_job(testing::long_job());
  const SubmitResult waiting = backend.submit_job(cornell_job(32, 1));
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });
  // The server stops once the client has seen three keep-alives (the guard only keeps a broken server from
  // hanging the test: with it, the stream would not be cut by the stop but by the client).
  std::mutex mutex;
  std::condition_variable seen_enough;
  bool three_keepalives = false;
  std::thread stopper([&] {
    std::unique_lock lock(mutex);
    seen_enough.wait_for(lock, std::chrono::seconds(120), [&] { return three_keepalives; });
    lock.unlock();
    server.stop();
  });
  std::string stream;
  const auto guard = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  bool guard_hit = false;
  HttpTestClient http(port);
  http.get_streaming("/v1/jobs/" + waiting.job.id() + "/events", [&](const char* d, size_t n) {
    stream.append(d, n);
    if (count_of(stream, ": keep-alive\n") >= 3) {
      std::lock_guard lock(mutex);
      three_keepalives = true;
      seen_enough.notify_all();
    }
    guard_hit = std::chrono::steady_clock::now() > guard;
    return !guard_hit;
  });
  stopper.join();
  serving.join();
  const v1::JobState waiting_state = backend.get_job(waiting.job.id()).state();
  backend.cancel_job(running.job.id());

  // (httplib cuts a chunked stream when the server stops, so the client sees a read error, not a clean end: what
  // counts is that it ends now and not when the job does.)
  EXPECT_NE(stream.find("retry: "), std::string::npos) << stream;
  EXPECT_NE(stream.find("event: job"), std::string::npos) << stream;
  EXPECT_NE(stream.find("\"state\":\"JOB_STATE_QUEUED\""), std::string::npos) << stream;
  EXPECT_EQ(count_of(stream, "event: job"), 1u) << stream;  // nothing changed: one event, then keep-alives only
  EXPECT_GE(count_of(stream, ": keep-alive\n"), 3u) << stream;
  // The stream ended because the server stopped: the job is still queued (behind one that never ends).
  EXPECT_FALSE(guard_hit);
  EXPECT_EQ(waiting_state, v1::JOB_STATE_QUEUED);
}

TEST(HttpServerInProcess, CancellingJobShowsOnItsEventStreamUntilItIsCancelled) {
  testing::TemporaryFolder folder;
  const std::string data = folder.path() + "/data";
  ServiceConfig config = testing::test_config(data);
  config.loaded_scene_cache = 0;
  Backend backend(config);
  HttpServerOptions options;
  options.access_log = false;
  HttpServer server(backend, options);
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });
  testing::StalledScene scene(backend, data);  // its job stays RUNNING, then CANCELLING, until release()
  const std::string id = backend.submit_job(testing::tiny_job(scene.id())).job.id();
  const std::string path = "/v1/jobs/" + id;

  std::string stream;
  HttpReply first_cancel, second_cancel, image, stats, listed;
  bool released = false;
  const auto guard = std::chrono::steady_clock::now() + std::chrono::seconds(240);  // against a hang only
  HttpTestClient http(port);
  const HttpReply reply = http.get_streaming(path + "/events", [&](const char* d, size_t n) {
    stream.append(d, n);
    if (std::chrono::steady_clock::now() > guard) {
      scene.release();
      return false;
    }
    HttpTestClient other(port);
    if (first_cancel.status == 0 && stream.find("\"state\":\"JOB_STATE_RUNNING\"") != std::string::npos) {
      first_cancel = other.send("POST", path + ":cancel");
    }
    if (!released && stream.find("\"state\":\"JOB_STATE_CANCELLING\"") != std::string::npos) {
      // Still cancelling (its worker is held): a second cancel changes nothing, its files are not ready.
      second_cancel = other.send("POST", path + ":cancel");
      image = other.get(path + "/image.exr");
      stats = other.get(path + "/stats.json");
      listed = other.get("/v1/jobs?state=cancelling");
      scene.release();
      released = true;
    }
    return true;
  });
  server.stop();
  serving.join();

  ASSERT_EQ(reply.status, 200) << reply;
  ASSERT_EQ(first_cancel.status, 200) << first_cancel;
  const Json answer = first_cancel.json();
  EXPECT_EQ(answer["state"], "JOB_STATE_CANCELLING");
  EXPECT_EQ(answer["history"].back()["reason"], "cancel requested by the client");
  ASSERT_TRUE(released) << stream;
  EXPECT_EQ(second_cancel.status, 200) << second_cancel;
  EXPECT_EQ(second_cancel.json(), answer);  // unchanged: no new history entry
  EXPECT_TRUE(is_error(image, 409, "not_ready"));
  EXPECT_NE(image.json()["error"]["message"].get<std::string>().find("cancelling"), std::string::npos) << image;
  EXPECT_TRUE(is_error(stats, 409, "not_ready"));
  ASSERT_EQ(listed.status, 200) << listed;
  ASSERT_EQ(listed.json()["jobs"].size(), 1u) << listed;
  EXPECT_EQ(listed.json()["jobs"][0]["id"], id);

  // The stream went on past CANCELLING and ended after CANCELLED, its last event.
  const size_t cancelling_at = stream.find("\"state\":\"JOB_STATE_CANCELLING\"");
  const size_t last_event = stream.rfind("event: job");
  ASSERT_NE(last_event, std::string::npos);
  EXPECT_LT(cancelling_at, last_event);
  EXPECT_NE(stream.find("\"state\":\"JOB_STATE_CANCELLED\"", last_event), std::string::npos) << stream;
  EXPECT_EQ(backend.get_job(id).state(), v1::JOB_STATE_CANCELLED);
}

TEST(HttpServerInProcess, EventStreamsBeyondTheLimitAre429) {
  testing::TemporaryFolder folder;
  Backend backend(testing::test_config(folder.path() + "/data"));
  HttpServerOptions options;
  options.threads = 18;  // 16 stay for ordinary requests: two streams may be open
  options.access_log = false;
  HttpServer server(backend, options);
  const SubmitResult running = backend.submit_job(testing::long_job());  // never ends by itself
  const SubmitResult waiting = backend.submit_job(cornell_job(32, 1));
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });

  const std::string path = "/v1/jobs/" + waiting.job.id() + "/events";
  std::atomic<int> streams_started{0};
  std::vector<std::thread> watchers;
  for (int i = 0; i < 2; ++i) {
    watchers.emplace_back([&] {
      HttpTestClient http(port);
      bool counted = false;
      http.get_streaming(path, [&](const char*, size_t) {
        if (!counted) streams_started.fetch_add(1);
        counted = true;
        return true;
      });
    });
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);  // a guard, not a measure
  while (streams_started.load() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  HttpTestClient http(port);
  const HttpReply third = http.get(path);
  const HttpReply job = http.get("/v1/jobs/" + waiting.job.id());  // ordinary requests still served
  server.stop();
  for (std::thread& t : watchers) t.join();
  serving.join();
  backend.cancel_job(running.job.id());

  EXPECT_EQ(streams_started.load(), 2);
  EXPECT_TRUE(is_error(third, 429, "resource_exhausted")) << third;
  EXPECT_GE(std::stoi(third.header("Retry-After").empty() ? "0" : third.header("Retry-After")), 1);
  EXPECT_EQ(job.status, 200) << job;
}

}  // namespace
}  // namespace dacrt::server::http_testing
