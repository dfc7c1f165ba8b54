// start_grpc_server in-process, over a Backend of a fresh data folder: the port it binds, the addresses it
// refuses, the health service, the metrics of every answered call, the end of watch streams when the client
// cancels or the server shuts down, and a cancel seen through a watch while the job is held CANCELLING.
#include "server/grpc/grpc_service.h"

#include <chrono>
#include <sstream>
#include <thread>

#include <grpcpp/completion_queue.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/support/byte_buffer.h>
#include <grpcpp/support/slice.h>
#include <gtest/gtest.h>

#include "tests/server/grpc/grpc_test_client.h"
#include "tests/server/support/stalled_scene.h"

namespace dacrt::server::testing::grpc_client {
namespace {

using namespace std::chrono_literals;

/// A Backend and the gRPC server over it, in this process.
struct InProcessServer {
  explicit InProcessServer(const std::string& token = {})
      : backend(config(data.path())), server(start_grpc_server(backend, "127.0.0.1:0", token, &port)),
        stub(connect_render_service("127.0.0.1:" + std::to_string(port))) {}
  ~InProcessServer() {
    if (server) server->Shutdown(std::chrono::system_clock::now() + 1s);
  }
  static ServiceConfig config(const std::string& data_dir) {
    ServiceConfig result;
    result.data_dir = data_dir;
    result.workers = 1;
    result.threads_per_job = 1;
    result.max_paths_per_wave = uint64_t(1) << 16;  // long_job() in small waves: little memory, quick to stop
    result.loaded_scene_cache = 0;                   // every job reads its scene's file (StalledScene)
    return result;
  }
  TemporaryFolder data;
  Backend backend;
  int port = 0;
  std::unique_ptr<grpc::Server> server;
  std::unique_ptr<Stub> stub;
};

/// The value of dacrt_requests_total{transport="grpc",code="<code>"} in the metrics (0 when absent).
double grpc_request_count(const Backend& backend, grpc::StatusCode code) {
  std::istringstream lines(backend.metrics_text());
  const std::string code_label = "code=\"" + std::to_string(static_cast<int>(code)) + "\"";
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("dacrt_requests_total{", 0) != 0) continue;
    if (line.find("transport=\"grpc\"") == std::string::npos || line.find(code_label) == std::string::npos) continue;
    return std::stod(line.substr(line.rfind(' ') + 1));
  }
  return 0;
}

/// Submits a long job and opens a watch on it that has seen the job running.
std::unique_ptr<grpc::ClientReader<v1::Job>> watch_running_job(Stub& stub, grpc::ClientContext& context) {
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = long_job();
  v1::Job job;
  const grpc::Status status = stub.SubmitJob(call_context().get(), submit, &job);
  EXPECT_TRUE(status.ok()) << status.error_message();
  v1::WatchJobRequest request;
  request.set_id(job.id());
  auto reader = stub.WatchJob(&context, request);
  while (reader->Read(&job) && job.state() != v1::JOB_STATE_RUNNING) {
  }
  EXPECT_EQ(job.state(), v1::JOB_STATE_RUNNING);
  return reader;
}

/// One call of `method` on the server at `port` by its serialized bytes, without generated code (for gRPC's own
/// services, whose stubs the project does not build): one request, one response, the final status.
grpc::Status raw_call(int port, const std::string& method, const std::string& request, std::string* response) {
  grpc::GenericStub stub(grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  grpc::CompletionQueue queue;
  auto context = call_context();
  auto call = stub.PrepareCall(context.get(), method, &queue);
  // Each step waits for its own completion; a step that fails (ok false) leaves the rest to Finish's status.
  auto step = [&](auto&& start) {
    void* tag = nullptr;
    bool ok = false;
    start(reinterpret_cast<void*>(1));
    return queue.Next(&tag, &ok) && ok;
  };
  grpc::Slice slice(request);
  grpc::ByteBuffer request_buffer(&slice, 1);
  grpc::ByteBuffer response_buffer;
  bool read = step([&](void* tag) { call->StartCall(tag); }) &&
              step([&](void* tag) { call->Write(request_buffer, tag); }) &&
              step([&](void* tag) { call->WritesDone(tag); }) &&
              step([&](void* tag) { call->Read(&response_buffer, tag); });
  grpc::Status status;
  step([&](void* tag) { call->Finish(&status, tag); });
  response->clear();
  std::vector<grpc::Slice> slices;
  if (read && response_buffer.Dump(&slices).ok())
    for (const grpc::Slice& part : slices) response->append(reinterpret_cast<const char*>(part.begin()), part.size());
  queue.Shutdown();
  void* tag = nullptr;
  bool ok = false;
  while (queue.Next(&tag, &ok)) {
  }
  return status;
}

TEST(GrpcService, BindsAFreePortAndServesRenderService) {
  InProcessServer server;
  ASSERT_GT(server.port, 0);
  v1::ListMethodsResponse methods;
  const grpc::Status status = server.stub->ListMethods(call_context().get(), {}, &methods);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(methods.methods_size(), 3);
}

TEST(GrpcService, AddressInUseIsRefusedNamingTheAddress) {
  InProcessServer first;
  const std::string address = "127.0.0.1:" + std::to_string(first.port);
  int port = -1;
  try {
    start_grpc_server(first.backend, address, {}, &port);
    ADD_FAILURE() << "a second server bound " << address;
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(address), std::string::npos) << error.what();
  }
  EXPECT_EQ(port, -1);
  // The first server is unharmed.
  v1::ListMethodsResponse methods;
  EXPECT_TRUE(first.stub->ListMethods(call_context().get(), {}, &methods).ok());
}

TEST(GrpcService, MalformedAddressIsRefusedNamingIt) {
  InProcessServer server;
  for (const std::string address : {"127.0.0.1:99999", "127.0.0.1:65536", "127.0.0.1:http-ish", "no-port-here", ":50051"}) {
    try {
      start_grpc_server(server.backend, address, {}, nullptr);
      ADD_FAILURE() << "bound " << address;
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(address), std::string::npos) << error.what();
    }
  }
}

TEST(GrpcService, EveryAnsweredCallIsCountedByItsStatusCode) {
  InProcessServer server("t0ken");
  const double ok_before = grpc_request_count(server.backend, grpc::StatusCode::OK);
  const double not_found_before = grpc_request_count(server.backend, grpc::StatusCode::NOT_FOUND);
  const double unauthenticated_before = grpc_request_count(server.backend, grpc::StatusCode::UNAUTHENTICATED);
  v1::ListMethodsResponse methods;
  ASSERT_TRUE(server.stub->ListMethods(call_context("t0ken").get(), {}, &methods).ok());
  ASSERT_TRUE(server.stub->ListMethods(call_context("t0ken").get(), {}, &methods).ok());
  v1::GetJobRequest request;
  request.set_id(std::string(32, 'c'));
  v1::Job job;
  ASSERT_EQ(server.stub->GetJob(call_context("t0ken").get(), request, &job).error_code(),
            grpc::StatusCode::NOT_FOUND);
  ASSERT_EQ(server.stub->GetJob(call_context().get(), request, &job).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(grpc_request_count(server.backend, grpc::StatusCode::OK), ok_before + 2);
  EXPECT_EQ(grpc_request_count(server.backend, grpc::StatusCode::NOT_FOUND), not_found_before + 1);
  EXPECT_EQ(grpc_request_count(server.backend, grpc::StatusCode::UNAUTHENTICATED), unauthenticated_before + 1);
}

TEST(GrpcService, HealthServiceAnswersServingWithoutAToken) {
  InProcessServer server("t0ken");
  // grpc.health.v1.HealthCheckRequest{service: ""} is the empty message; the answer
  // HealthCheckResponse{status: SERVING (1)} is field 1, varint 1: the bytes 08 01.
  std::string response;
  const grpc::Status status = raw_call(server.port, "/grpc.health.v1.Health/Check", "", &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response, std::string("\x08\x01", 2));
}

TEST(GrpcService, ReflectionListsRenderService) {
  InProcessServer server("t0ken");
  // ServerReflectionRequest{list_services: ""}: field 7, length-delimited, empty. The answer names the services.
  std::string response;
  const grpc::Status status = raw_call(
      server.port, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", std::string("\x3a\x00", 2),
      &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_NE(response.find("dacrt.v1.RenderService"), std::string::npos);
  EXPECT_NE(response.find("grpc.health.v1.Health"), std::string::npos);
}

TEST(GrpcService, WatchEndsOnTheServerWhenTheClientCancels) {
  InProcessServer server;
  auto context = call_context();
  auto reader = watch_running_job(*server.stub, *context);
  const double cancelled_before = grpc_request_count(server.backend, grpc::StatusCode::CANCELLED);
  context->TryCancel();
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  // The server's side of the watch returns (and is counted) although the job is still running. (The deadline is
  // a guard against a hang; the server looks every 200 ms.)
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (grpc_request_count(server.backend, grpc::StatusCode::CANCELLED) == cancelled_before &&
         std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(20ms);
  EXPECT_EQ(grpc_request_count(server.backend, grpc::StatusCode::CANCELLED), cancelled_before + 1);
}

TEST(GrpcService, CallsBeyondTheThreadLimitAreRefusedAndTheServerRecovers) {
  InProcessServer server;
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = long_job();
  v1::Job job;
  ASSERT_TRUE(server.stub->SubmitJob(call_context().get(), submit, &job).ok());
  // Watches of an unfinished job each hold a server thread; open more than there are.
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  std::vector<std::unique_ptr<grpc::ClientReader<v1::Job>>> open_watches;
  int refused = 0;
  for (int i = 0; i < kMaxGrpcServerThreads + 8; ++i) {
    contexts.push_back(call_context());
    v1::WatchJobRequest request;
    request.set_id(job.id());
    auto reader = server.stub->WatchJob(contexts.back().get(), request);
    v1::Job update;
    if (reader->Read(&update)) {
      open_watches.push_back(std::move(reader));
      continue;
    }
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
    ++refused;
  }
  EXPECT_GE(refused, 8);
  EXPECT_LE(open_watches.size(), size_t(kMaxGrpcServerThreads));
  for (const auto& context : contexts) context->TryCancel();
  for (const auto& reader : open_watches) reader->Finish();
  // The threads come back: calls are served again.
  v1::ListMethodsResponse methods;
  grpc::Status status = server.stub->ListMethods(call_context().get(), {}, &methods);
  const auto give_up = std::chrono::steady_clock::now() + 60s;  // a guard against a hang, not a measure
  while (!status.ok() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(50ms);
    status = server.stub->ListMethods(call_context().get(), {}, &methods);
  }
  EXPECT_TRUE(status.ok()) << status.error_message();
}

TEST(GrpcService, ShutdownWithADeadlineEndsARunningWatch) {
  InProcessServer server;
  auto context = call_context();
  auto reader = watch_running_job(*server.stub, *context);
  const auto started = std::chrono::steady_clock::now();
  server.server->Shutdown(std::chrono::system_clock::now() + 200ms);
  // Shutdown returns only once every handler has (a watch that ignored the cancellation would hold it forever):
  // that it returned while the job still runs (it never ends by itself) is the event; the bound is only a guard.
  EXPECT_LT(std::chrono::steady_clock::now() - started, 60s);
  const std::vector<v1::Job> jobs = server.backend.list_jobs();
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].state(), v1::JOB_STATE_RUNNING);
  v1::Job job;
  while (reader->Read(&job)) {
  }
  EXPECT_FALSE(reader->Finish().ok());
  server.server.reset();
}

TEST(GrpcService, CancelOfARunningJobAnswersCancellingAndItsWatchEndsWithCancelled) {
  InProcessServer server;
  // The job's worker is held in its scene load, so the job stays RUNNING, then CANCELLING, until release().
  StalledScene scene(server.backend, server.data.path());
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = tiny_job(scene.id());
  v1::Job job;
  ASSERT_TRUE(server.stub->SubmitJob(call_context().get(), submit, &job).ok());
  auto context = call_context({}, 120);
  v1::WatchJobRequest watch;
  watch.set_id(job.id());
  auto reader = server.stub->WatchJob(context.get(), watch);
  std::vector<v1::Job> seen;
  bool running = false;
  read_until(*reader, [](const v1::Job& update) { return update.state() == v1::JOB_STATE_RUNNING; }, &running, &seen);
  ASSERT_TRUE(running);

  v1::CancelJobRequest cancel;
  cancel.set_id(job.id());
  v1::Job answer;
  grpc::Status status = server.stub->CancelJob(call_context().get(), cancel, &answer);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(answer.state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(answer.history().rbegin()->reason(), "cancel requested by the client");
  // The watch sends the change, and goes on: CANCELLING is not final.
  bool cancelling = false;
  const v1::Job update =
      read_until(*reader, [](const v1::Job& u) { return u.state() == v1::JOB_STATE_CANCELLING; }, &cancelling, &seen);
  ASSERT_TRUE(cancelling);
  EXPECT_EQ(update.SerializeAsString(), answer.SerializeAsString());

  // A second cancel: OK and the job unchanged.
  v1::Job again;
  status = server.stub->CancelJob(call_context().get(), cancel, &again);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(again.SerializeAsString(), answer.SerializeAsString());
  // Its outputs are refused as a running job's.
  std::string bytes;
  status = read_output(*server.stub, job.id(), v1::OUTPUT_KIND_EXR, &bytes);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("cancelling"), std::string::npos) << status.error_message();
  v1::GetStatisticsRequest statistics_request;
  statistics_request.set_job_id(job.id());
  v1::Statistics statistics;
  EXPECT_EQ(server.stub->GetStatistics(call_context().get(), statistics_request, &statistics).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  v1::ListJobsRequest list_request;
  list_request.set_state(v1::JOB_STATE_CANCELLING);
  v1::ListJobsResponse listed;
  ASSERT_TRUE(server.stub->ListJobs(call_context().get(), list_request, &listed).ok());
  ASSERT_EQ(listed.jobs_size(), 1);
  EXPECT_EQ(listed.jobs(0).id(), job.id());

  // The worker lets go: the watch's last update is CANCELLED, and the stream ends.
  scene.release();
  for (v1::Job next; reader->Read(&next);) seen.push_back(next);
  status = reader->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(seen.back().history().rbegin()->reason(), "cancelled by the client");
  for (size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(is_final(seen[i].state())) << "update " << i;
  for (size_t i = 1; i < seen.size(); ++i)
    EXPECT_NE(seen[i].SerializeAsString(), seen[i - 1].SerializeAsString()) << "update " << i << " repeats";
  status = server.stub->CancelJob(call_context().get(), cancel, &again);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::ALREADY_EXISTS);
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
