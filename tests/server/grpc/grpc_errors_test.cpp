// Bad requests over gRPC against the real dacrt-server: unknown ids, invalid fields (named in the trailing
// metadata "dacrt-error-field"), oversize uploads and wrong tokens each get their status code, and the server
// keeps serving after all of them.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tests/server/grpc/grpc_test_client.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing::grpc_client {
namespace {

const std::string kUnknownSceneId(64, 'a');
const std::string kUnknownJobId(32, 'b');

grpc::StatusCode submit_status(Stub& stub, const v1::RenderJob& spec, std::string* field = nullptr,
                               std::string* message = nullptr) {
  auto context = call_context();
  v1::SubmitJobRequest request;
  *request.mutable_job() = spec;
  v1::Job job;
  const grpc::Status status = stub.SubmitJob(context.get(), request, &job);
  if (field) *field = trailing_metadata(*context, "dacrt-error-field");
  if (message) *message = status.error_message();
  return status.error_code();
}

/// The server answers a good request completely: ListMethods and a tiny render.
void expect_still_serving(Stub& stub, const std::string& token = {}) {
  v1::ListMethodsResponse methods;
  EXPECT_TRUE(stub.ListMethods(call_context(token).get(), {}, &methods).ok());
  EXPECT_EQ(methods.methods_size(), 3);
  v1::SubmitJobRequest request;
  *request.mutable_job() = tiny_job();
  v1::Job job;
  const grpc::Status status = stub.SubmitJob(call_context(token).get(), request, &job);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(wait_for_final_state(stub, job.id(), token).state(), v1::JOB_STATE_SUCCEEDED);
}

class GrpcErrors : public SharedServerTest<GrpcErrors> {
 public:
  static std::vector<std::string> server_args() { return {}; }
};

TEST_F(GrpcErrors, UnknownOrMalformedIdsAreNotFoundInEveryCall) {
  for (const std::string& id : {kUnknownSceneId, std::string("no-such-scene"), std::string("../jobs"),
                                std::string(""), kUnknownJobId}) {
    SCOPED_TRACE("id \"" + id + "\"");
    v1::GetSceneRequest get_scene;
    get_scene.set_id(id);
    v1::Scene scene;
    EXPECT_EQ(stub().GetScene(call_context().get(), get_scene, &scene).error_code(), grpc::StatusCode::NOT_FOUND);
    v1::DeleteSceneRequest delete_scene;
    delete_scene.set_id(id);
    v1::DeleteSceneResponse deleted;
    EXPECT_EQ(stub().DeleteScene(call_context().get(), delete_scene, &deleted).error_code(),
              grpc::StatusCode::NOT_FOUND);
    v1::GetJobRequest get_job;
    get_job.set_id(id);
    v1::Job job;
    EXPECT_EQ(stub().GetJob(call_context().get(), get_job, &job).error_code(), grpc::StatusCode::NOT_FOUND);
    v1::CancelJobRequest cancel;
    cancel.set_id(id);
    EXPECT_EQ(stub().CancelJob(call_context().get(), cancel, &job).error_code(), grpc::StatusCode::NOT_FOUND);
    v1::GetStatisticsRequest statistics_request;
    statistics_request.set_job_id(id);
    v1::Statistics statistics;
    EXPECT_EQ(stub().GetStatistics(call_context().get(), statistics_request, &statistics).error_code(),
              grpc::StatusCode::NOT_FOUND);
    std::string bytes;
    EXPECT_EQ(read_output(stub(), id, v1::OUTPUT_KIND_EXR, &bytes).error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_TRUE(bytes.empty());

    auto context = call_context();
    v1::WatchJobRequest watch;
    watch.set_id(id);
    auto reader = stub().WatchJob(context.get(), watch);
    EXPECT_FALSE(reader->Read(&job));
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::NOT_FOUND);
  }
  v1::RenderJob spec = tiny_job(kUnknownSceneId);
  EXPECT_EQ(submit_status(stub(), spec), grpc::StatusCode::NOT_FOUND);
}

TEST_F(GrpcErrors, InvalidFieldsAreNamedInTheMessageAndTheTrailingMetadata) {
  const double nan = std::nan("");
  const std::vector<std::pair<std::string, std::function<void(v1::RenderJob&)>>> cases = {
      {"width", [](v1::RenderJob& j) { j.set_width(0); }},
      {"width", [](v1::RenderJob& j) { j.set_width(8193); }},
      {"height", [](v1::RenderJob& j) { j.set_height(-32); }},
      {"spp", [](v1::RenderJob& j) { j.set_spp(0); }},
      {"bounces", [](v1::RenderJob& j) { j.set_bounces(-1); }},
      {"bounces", [](v1::RenderJob& j) { j.set_bounces(1000); }},
      {"threads", [](v1::RenderJob& j) { j.set_threads(-1); }},
      {"method", [](v1::RenderJob& j) { j.set_method("naive"); }},
      {"method", [](v1::RenderJob& j) { j.set_method("bvh"); }},
      {"camera.pose.eye.x", [nan](v1::RenderJob& j) { j.mutable_camera()->mutable_pose()->mutable_eye()->set_x(nan); }},
      {"environment.radiance.y", [](v1::RenderJob& j) { j.mutable_environment()->mutable_radiance()->set_y(-1); }},
      {"clientToken", [](v1::RenderJob& j) { j.set_client_token(std::string(129, 't')); }},
  };
  v1::ListJobsResponse before;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), {}, &before).ok());
  for (const auto& [expected_field, spoil] : cases) {
    v1::RenderJob spec = tiny_job();
    spoil(spec);
    std::string field, message;
    EXPECT_EQ(submit_status(stub(), spec, &field, &message), grpc::StatusCode::INVALID_ARGUMENT) << expected_field;
    EXPECT_EQ(field, expected_field) << message;
    EXPECT_EQ(message.rfind(expected_field + ": ", 0), 0u) << message;
  }
  v1::ListJobsResponse after;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), {}, &after).ok());
  EXPECT_EQ(after.jobs_size(), before.jobs_size()) << "a refused job was stored";
}

TEST_F(GrpcErrors, InvalidListJobsArgumentsAreNamed) {
  const std::vector<std::pair<std::string, v1::ListJobsRequest>> cases = [] {
    v1::ListJobsRequest negative_limit, unknown_state;
    negative_limit.set_limit(-1);
    unknown_state.set_state(static_cast<v1::JobState>(42));  // proto3 enums are open: any number arrives
    return std::vector<std::pair<std::string, v1::ListJobsRequest>>{{"limit", negative_limit},
                                                                     {"state", unknown_state}};
  }();
  for (const auto& [expected_field, request] : cases) {
    auto context = call_context();
    v1::ListJobsResponse response;
    EXPECT_EQ(stub().ListJobs(context.get(), request, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(trailing_metadata(*context, "dacrt-error-field"), expected_field);
  }
}

TEST_F(GrpcErrors, BrokenScenesAreRefusedWithTheReason) {
  const std::string glb = make_test_glb();
  std::string unsent_bin;
  const std::vector<std::pair<std::string, std::vector<SceneFile>>> cases = {
      {"truncated glb", {{"cut.glb", glb.substr(0, glb.size() / 2)}}},
      {"not a glb", {{"text.glb", "this is not a binary glTF"}}},
      {"gltf without its buffer", {{"lonely.gltf", make_test_gltf("missing.bin", &unsent_bin)}}},
      {"a folder in the name", {{"../escape.glb", glb}}},
      {"no file at all", {}},
  };
  for (const auto& [what, files] : cases) {
    v1::Scene scene;
    const grpc::Status status = upload_scene(stub(), *call_context(), files, 1 << 16, &scene);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << what << ": " << status.error_message();
    EXPECT_FALSE(status.error_message().empty()) << what;
  }
  // Data before any file name: the stream itself is malformed.
  auto context = call_context();
  v1::Scene scene;
  auto writer = stub().UploadScene(context.get(), &scene);
  v1::SceneChunk nameless;
  nameless.set_data(glb);
  writer->Write(nameless);
  writer->WritesDone();
  EXPECT_EQ(writer->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(trailing_metadata(*context, "dacrt-error-field"), "fileName");
}

TEST_F(GrpcErrors, MessageOverTheReceiveLimitIsResourceExhausted) {
  v1::Scene scene;
  const std::string nine_mib(9 << 20, 'x');
  const grpc::Status status = upload_scene(stub(), *call_context(), {{"huge.glb", nine_mib}}, nine_mib.size(), &scene);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
}

TEST_F(GrpcErrors, ServerStillServesAfterBadRequests) {
  for (int i = 0; i < 20; ++i) {
    v1::RenderJob spec = tiny_job();
    spec.set_spp(-i);
    EXPECT_EQ(submit_status(stub(), spec), grpc::StatusCode::INVALID_ARGUMENT);
    v1::Scene scene;
    EXPECT_FALSE(upload_scene(stub(), *call_context(), {{"bad.glb", std::string(i, 'g')}}, 4, &scene).ok());
  }
  expect_still_serving(stub());
}

// --- a small upload limit -------------------------------------------------------------------------------------

class GrpcUploadLimit : public SharedServerTest<GrpcUploadLimit> {
 public:
  static std::vector<std::string> server_args() { return {"--max-upload-mb", "1"}; }
};

TEST_F(GrpcUploadLimit, UploadOverTheLimitIsRefusedWithoutWaitingForItsEnd) {
  auto context = call_context({}, 20);
  v1::Scene scene;
  auto writer = stub().UploadScene(context.get(), &scene);
  v1::SceneChunk chunk;
  chunk.set_file_name("big.glb");
  chunk.set_data(std::string(256 << 10, 'x'));
  // 1.25 MiB, over the 1 MiB limit, and then no WritesDone: the server must answer on its own.
  for (int i = 0; i < 5 && writer->Write(chunk); ++i) chunk.clear_file_name();
  const grpc::Status status = writer->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  EXPECT_NE(status.error_message().find("limit"), std::string::npos) << status.error_message();

  // A scene under the limit still goes in, so the limit is the one asked for, not a smaller one.
  const std::string glb = make_test_glb();
  const grpc::Status small = upload_scene(stub(), *call_context(), {{"small.glb", glb}}, 1 << 16, &scene);
  EXPECT_TRUE(small.ok()) << small.error_message();
  expect_still_serving(stub());
}

TEST_F(GrpcUploadLimit, JustOverTheLimitInManySmallChunksIsRefused) {
  const std::string bytes((1 << 20) + 1, 'x');  // one byte over, name aside
  v1::Scene scene;
  const grpc::Status status = upload_scene(stub(), *call_context(), {{"x.glb", bytes}}, 1 << 15, &scene);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
}

// --- a token --------------------------------------------------------------------------------------------------

const std::string kToken = "grpc-test-s3cret";

class GrpcToken : public SharedServerTest<GrpcToken> {
 public:
  static std::vector<std::string> server_args() { return {"--token", kToken}; }
};

/// Every RPC once with the given context maker; the status codes in call order.
std::vector<grpc::StatusCode> call_every_rpc(Stub& stub, const std::function<std::unique_ptr<grpc::ClientContext>()>& context) {
  std::vector<grpc::StatusCode> codes;
  v1::Scene scene;
  v1::Job job;
  {
    auto c = context();
    auto writer = stub.UploadScene(c.get(), &scene);
    v1::SceneChunk chunk;
    chunk.set_file_name("t.glb");
    chunk.set_data(make_test_glb());
    writer->Write(chunk);
    writer->WritesDone();
    codes.push_back(writer->Finish().error_code());
  }
  v1::GetSceneRequest get_scene;
  get_scene.set_id("cornell");
  codes.push_back(stub.GetScene(context().get(), get_scene, &scene).error_code());
  v1::ListScenesResponse scenes;
  codes.push_back(stub.ListScenes(context().get(), {}, &scenes).error_code());
  v1::DeleteSceneRequest delete_scene;
  delete_scene.set_id(kUnknownSceneId);
  v1::DeleteSceneResponse deleted;
  codes.push_back(stub.DeleteScene(context().get(), delete_scene, &deleted).error_code());
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = tiny_job();
  codes.push_back(stub.SubmitJob(context().get(), submit, &job).error_code());
  v1::GetJobRequest get_job;
  get_job.set_id(kUnknownJobId);
  codes.push_back(stub.GetJob(context().get(), get_job, &job).error_code());
  {
    auto c = context();
    v1::WatchJobRequest watch;
    watch.set_id(kUnknownJobId);
    auto reader = stub.WatchJob(c.get(), watch);
    while (reader->Read(&job)) {
    }
    codes.push_back(reader->Finish().error_code());
  }
  v1::CancelJobRequest cancel;
  cancel.set_id(kUnknownJobId);
  codes.push_back(stub.CancelJob(context().get(), cancel, &job).error_code());
  v1::ListJobsResponse jobs;
  codes.push_back(stub.ListJobs(context().get(), {}, &jobs).error_code());
  {
    auto c = context();
    v1::GetImageRequest image;
    image.set_job_id(kUnknownJobId);
    auto reader = stub.GetImage(c.get(), image);
    v1::ImageChunk chunk;
    while (reader->Read(&chunk)) {
    }
    codes.push_back(reader->Finish().error_code());
  }
  v1::GetStatisticsRequest statistics_request;
  statistics_request.set_job_id(kUnknownJobId);
  v1::Statistics statistics;
  codes.push_back(stub.GetStatistics(context().get(), statistics_request, &statistics).error_code());
  v1::ListMethodsResponse methods;
  codes.push_back(stub.ListMethods(context().get(), {}, &methods).error_code());
  return codes;
}

TEST_F(GrpcToken, EveryCallWithoutTheRightTokenIsUnauthenticatedAndChangesNothing) {
  const std::vector<std::function<std::unique_ptr<grpc::ClientContext>()>> wrong = {
      [] { return call_context(); },                       // no metadata
      [] { return call_context("grpc-test-s3creT"); },     // one letter off
      [] { return call_context(kToken + "x"); },           // longer
      [] { return call_context(kToken.substr(1)); },       // shorter
      [] {
        auto context = call_context();
        context->AddMetadata("authorization", "Basic " + kToken);
        return context;
      },
  };
  v1::ListScenesResponse scenes_before;
  ASSERT_TRUE(stub().ListScenes(call_context(kToken).get(), {}, &scenes_before).ok());
  v1::ListJobsResponse jobs_before;
  ASSERT_TRUE(stub().ListJobs(call_context(kToken).get(), {}, &jobs_before).ok());
  for (size_t i = 0; i < wrong.size(); ++i) {
    const std::vector<grpc::StatusCode> codes = call_every_rpc(stub(), wrong[i]);
    ASSERT_EQ(codes.size(), 12u);
    for (size_t rpc = 0; rpc < codes.size(); ++rpc)
      EXPECT_EQ(codes[rpc], grpc::StatusCode::UNAUTHENTICATED) << "context " << i << ", rpc " << rpc;
  }
  // Nothing of the refused calls took effect.
  v1::ListScenesResponse scenes;
  ASSERT_TRUE(stub().ListScenes(call_context(kToken).get(), {}, &scenes).ok());
  EXPECT_EQ(scenes.scenes_size(), scenes_before.scenes_size());
  v1::ListJobsResponse jobs;
  ASSERT_TRUE(stub().ListJobs(call_context(kToken).get(), {}, &jobs).ok());
  EXPECT_EQ(jobs.jobs_size(), jobs_before.jobs_size());
}

TEST_F(GrpcToken, TheRightTokenIsServed) {
  const std::vector<grpc::StatusCode> codes = call_every_rpc(stub(), [] { return call_context(kToken); });
  // UploadScene, GetScene, ListScenes OK; the unknown ids NOT_FOUND; SubmitJob, ListJobs, ListMethods OK.
  const std::vector<grpc::StatusCode> expected = {
      grpc::StatusCode::OK,        grpc::StatusCode::OK,        grpc::StatusCode::OK,
      grpc::StatusCode::NOT_FOUND, grpc::StatusCode::OK,        grpc::StatusCode::NOT_FOUND,
      grpc::StatusCode::NOT_FOUND, grpc::StatusCode::NOT_FOUND, grpc::StatusCode::OK,
      grpc::StatusCode::NOT_FOUND, grpc::StatusCode::NOT_FOUND, grpc::StatusCode::OK,
  };
  EXPECT_EQ(codes, expected);
  expect_still_serving(stub(), kToken);
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
