#pragma once
// What the gRPC tests share: a RenderService client of a real dacrt-server (the generated stub on an insecure
// channel, as a user's program would have), call contexts with a token and a deadline, and small helpers for the
// streams (upload in chunks, read an output, wait for a job). Header-only: tests/server/CMakeLists.txt builds
// every *_test.cpp and lists its support files by name.

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/client_context.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <gtest/gtest.h>

#include "dacrt/v1/render.grpc.pb.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_jobs.h"

// A namespace of their own (inside dacrt::server::testing, so tiny_job and is_final of support/test_jobs.h are
// found unqualified): the core fixture has a long_job of its own.
namespace dacrt::server::testing::grpc_client {

using Stub = v1::RenderService::Stub;

inline std::unique_ptr<Stub> connect_render_service(const std::string& target) {
  return v1::RenderService::NewStub(grpc::CreateChannel(target, grpc::InsecureChannelCredentials()));
}

/// A context for one call: "authorization: Bearer <token>" unless the token is empty, and a deadline so that a
/// hanging server fails the test instead of stopping the suite.
inline std::unique_ptr<grpc::ClientContext> call_context(const std::string& token = {}, int deadline_seconds = 30) {
  auto context = std::make_unique<grpc::ClientContext>();
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(deadline_seconds));
  return context;
}

/// The value of a trailing metadata entry of a finished call ("" when absent).
inline std::string trailing_metadata(const grpc::ClientContext& context, const std::string& key) {
  const auto& metadata = context.GetServerTrailingMetadata();
  const auto entry = metadata.find(key);
  return entry == metadata.end() ? std::string() : std::string(entry->second.data(), entry->second.size());
}

struct SceneFile {
  std::string name;
  std::string bytes;
};

/// UploadScene with each file cut into chunks of at most chunk_bytes (its first chunk carries the name); the
/// very first chunk carries `scene_name` when there is one.
inline grpc::Status upload_scene(Stub& stub, grpc::ClientContext& context, const std::vector<SceneFile>& files,
                                 size_t chunk_bytes, v1::Scene* scene, const std::string& scene_name = {}) {
  auto writer = stub.UploadScene(&context, scene);
  bool first = true;
  for (const SceneFile& file : files) {
    size_t offset = 0;
    do {
      v1::SceneChunk chunk;
      if (first) chunk.set_name(scene_name);
      first = false;
      if (offset == 0) chunk.set_file_name(file.name);
      chunk.set_data(file.bytes.substr(offset, chunk_bytes));
      offset += chunk_bytes;
      if (!writer->Write(chunk)) return writer->Finish();  // the server answered early (an error)
    } while (offset < file.bytes.size());
  }
  writer->WritesDone();
  return writer->Finish();
}

/// A job that never ends by itself within a test, on any machine: 2^28 paths (the most a job may have) of up to
/// 32 bounces, which is minutes even on many fast cores. Tests that need a job still running (or one still queued
/// behind it) when they act use it, and cancel it or stop the server.
inline v1::RenderJob long_job() {
  v1::RenderJob job = tiny_job();
  job.set_width(128);
  job.set_height(128);
  job.set_spp(16384);
  job.set_bounces(32);
  return job;
}

/// Reads a watch until `done(update)` holds or the stream ends; returns the last update read (and whether `done`
/// held through *reached).
template <typename Done>
v1::Job read_until(grpc::ClientReader<v1::Job>& reader, Done&& done, bool* reached = nullptr,
                   std::vector<v1::Job>* seen = nullptr) {
  v1::Job update;
  bool found = false;
  while (!found && reader.Read(&update)) {
    if (seen) seen->push_back(update);
    found = done(update);
  }
  if (reached) *reached = found;
  return update;
}

/// GetJob until the job reaches a final state or `timeout` passes (then the last state seen; a guard against a
/// hang, not a measure).
inline v1::Job wait_for_final_state(Stub& stub, const std::string& job_id, const std::string& token = {},
                                    std::chrono::seconds timeout = std::chrono::seconds(120)) {
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  v1::Job job;
  while (std::chrono::steady_clock::now() < give_up) {
    v1::GetJobRequest request;
    request.set_id(job_id);
    const grpc::Status status = stub.GetJob(call_context(token).get(), request, &job);
    if (!status.ok()) {
      ADD_FAILURE() << "GetJob " << job_id << ": " << status.error_message();
      break;
    }
    if (is_final(job.state())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return job;
}

/// GetImage into one byte string; the chunks' sizes and the first chunk go to the optional outputs.
inline grpc::Status read_output(Stub& stub, const std::string& job_id, v1::OutputKind kind, std::string* bytes,
                                v1::ImageChunk* first_chunk = nullptr, std::vector<size_t>* chunk_sizes = nullptr,
                                const std::string& token = {}) {
  auto context = call_context(token);
  v1::GetImageRequest request;
  request.set_job_id(job_id);
  request.set_kind(kind);
  auto reader = stub.GetImage(context.get(), request);
  v1::ImageChunk chunk;
  bool first = true;
  bytes->clear();
  while (reader->Read(&chunk)) {
    if (first && first_chunk) *first_chunk = chunk;
    first = false;
    if (chunk_sizes) chunk_sizes->push_back(chunk.data().size());
    *bytes += chunk.data();
  }
  return reader->Finish();
}

/// A dacrt-server on free ports with a fresh data folder, and a client of its gRPC port.
struct RunningServer {
  explicit RunningServer(const std::vector<std::string>& extra_args = {})
      : process(data.path(), extra_args), stub(connect_render_service(process.grpc_target())) {}
  TemporaryFolder data;
  ServerProcess process;
  std::unique_ptr<Stub> stub;
};

/// A fixture whose tests share one server: the first test starts it with Derived::server_args(), the end of the
/// suite stops it. ctest runs each test in a process of its own, so there every test gets a fresh server; running
/// the binary by hand starts one per suite. Tests must therefore not depend on what others left behind.
template <class Derived>
class SharedServerTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { server_.reset(); }
  void SetUp() override {
    if (!server_) {
      ASSERT_NO_THROW(server_ = std::make_unique<RunningServer>(Derived::server_args()));
    }
  }
  static RunningServer& server() { return *server_; }
  static Stub& stub() { return *server_->stub; }

 private:
  static inline std::unique_ptr<RunningServer> server_;
};

}  // namespace dacrt::server::testing::grpc_client
