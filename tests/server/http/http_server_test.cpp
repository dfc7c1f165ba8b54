// HttpServer in this process over a real Backend (cpp-httplib's ServerTest idea: listen on a thread, a real client,
// then stop and join), for what the dacrt-server binary cannot show quickly: an idle event stream gets keep-alive
// comments, and stop() ends open event streams instead of waiting for their jobs.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "server/core/backend.h"
#include "server/http/http_server.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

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

TEST(HttpServerInProcess, IdleEventStreamGetsKeepAlivesAndStopEndsIt) {
  testing::TemporaryFolder folder;
  Backend backend(testing::test_config(folder.path() + "/data"));
  HttpServerOptions options;
  options.event_keepalive_interval = std::chrono::milliseconds(100);
  options.access_log = false;
  HttpServer server(backend, options);
  // The watched job waits behind one that renders for a long time: its stream has nothing to say for a while.
  const SubmitResult running = backend.submit_job(cornell_job(512, 1024));
  const SubmitResult waiting = backend.submit_job(cornell_job(32, 1));
  const int port = server.bind("127.0.0.1", 0);
  std::thread serving([&] { server.run(); });
  std::string stream;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    server.stop();
  });
  const auto start = std::chrono::steady_clock::now();
  HttpTestClient http(port);
  const HttpReply reply = http.get_streaming("/v1/jobs/" + waiting.job.id() + "/events", [&](const char* d, size_t n) {
    stream.append(d, n);
    return true;
  });
  const auto streamed = std::chrono::steady_clock::now() - start;
  stopper.join();
  serving.join();
  const v1::JobState waiting_state = backend.get_job(waiting.job.id()).state();
  backend.cancel_job(running.job.id());

  // (httplib cuts a chunked stream when the server stops, so the client sees a read error, not a clean end: what
  // counts is that it ends now and not when the job does.)
  EXPECT_NE(stream.find("retry: "), std::string::npos) << stream;
  EXPECT_NE(stream.find("event: job"), std::string::npos) << stream;
  EXPECT_NE(stream.find("\"state\":\"JOB_STATE_QUEUED\""), std::string::npos) << stream;
  size_t keepalives = 0;
  for (size_t at = stream.find(": keep-alive\n"); at != std::string::npos; at = stream.find(": keep-alive\n", at + 1)) {
    ++keepalives;
  }
  EXPECT_GE(keepalives, 3u) << stream;  // ~6 in 700 ms at one per 100 ms
  // The stream ended because the server stopped (the job is still queued), well before any job could finish.
  EXPECT_LT(streamed, std::chrono::seconds(5));
  EXPECT_EQ(waiting_state, v1::JOB_STATE_QUEUED);
}

TEST(HttpServerInProcess, EventStreamsBeyondTheLimitAre429) {
  testing::TemporaryFolder folder;
  Backend backend(testing::test_config(folder.path() + "/data"));
  HttpServerOptions options;
  options.threads = 18;  // 16 stay for ordinary requests: two streams may be open
  options.access_log = false;
  HttpServer server(backend, options);
  const SubmitResult running = backend.submit_job(cornell_job(512, 1024));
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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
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
