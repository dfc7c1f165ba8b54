// A frame job over gRPC: SubmitJob with frames, WatchJob following the frames' progress (frames done never going
// back, the current frame named) to the end, GetImage and GetStatistics of one frame (GetImageRequest.frame),
// NOT_FOUND naming a frame the job does not have, and INVALID_ARGUMENT naming a bad range's field.
#include <gtest/gtest.h>

#include "tests/server/grpc/grpc_test_client.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing::grpc_client {
namespace {

class GrpcFrames : public SharedServerTest<GrpcFrames> {
 public:
  static std::vector<std::string> server_args() { return {"--workers", "1", "--threads-per-job", "1"}; }
};

std::string upload_animated(Stub& stub) {
  v1::Scene scene;
  const grpc::Status status =
      upload_scene(stub, *call_context(), {{"animated.glb", make_animated_test_glb()}}, 1 << 20, &scene);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return scene.id();
}

v1::RenderJob frame_job(const std::string& scene, int start, int end, double fps) {
  v1::RenderJob job = tiny_job(scene);
  job.set_width(16);
  job.set_height(16);
  job.set_threads(1);
  job.mutable_frames()->set_start(start);
  job.mutable_frames()->set_end(end);
  job.mutable_frames()->set_fps(fps);
  return job;
}

TEST_F(GrpcFrames, WatchFollowsTheFramesAndEachFrameIsServed) {
  const std::string scene = upload_animated(stub());
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = frame_job(scene, 0, 4, 2);
  v1::Job job;
  ASSERT_TRUE(stub().SubmitJob(call_context().get(), submit, &job).ok());
  EXPECT_EQ(job.spec().frames().step(), 1);  // the default, filled in

  auto context = call_context({}, 120);
  v1::WatchJobRequest watch;
  watch.set_id(job.id());
  auto reader = stub().WatchJob(context.get(), watch);
  int done = 0;
  bool saw_current_frame = false;
  v1::Job update;
  while (reader->Read(&update)) {
    EXPECT_GE(update.progress().frames_done(), done);  // never back
    done = update.progress().frames_done();
    if (update.state() == v1::JOB_STATE_RUNNING) {
      EXPECT_EQ(update.progress().frames_total(), 5) << update.DebugString();
      saw_current_frame = saw_current_frame || update.progress().has_frame();
    }
  }
  ASSERT_TRUE(reader->Finish().ok());
  ASSERT_EQ(update.state(), v1::JOB_STATE_SUCCEEDED) << update.DebugString();
  EXPECT_EQ(done, 5);
  EXPECT_TRUE(saw_current_frame);
  ASSERT_EQ(update.finished_frames_size(), 5);

  for (int frame = 0; frame <= 4; ++frame) {
    auto image_context = call_context();
    v1::GetImageRequest request;
    request.set_job_id(job.id());
    request.set_kind(v1::OUTPUT_KIND_EXR);
    request.set_frame(frame);
    auto image = stub().GetImage(image_context.get(), request);
    std::string bytes;
    v1::ImageChunk chunk;
    while (image->Read(&chunk)) bytes += chunk.data();
    ASSERT_TRUE(image->Finish().ok()) << frame;
    EXPECT_TRUE(bytes.starts_with("\x76\x2f\x31\x01")) << frame;  // the OpenEXR magic number

    v1::GetStatisticsRequest stats_request;
    stats_request.set_job_id(job.id());
    stats_request.set_frame(frame);
    v1::Statistics stats;
    ASSERT_TRUE(stub().GetStatistics(call_context().get(), stats_request, &stats).ok()) << frame;
    EXPECT_NE(stats.report_json().find('{'), std::string::npos);
  }

  auto missing_context = call_context();
  v1::GetImageRequest missing;
  missing.set_job_id(job.id());
  missing.set_frame(5);
  auto reader_missing = stub().GetImage(missing_context.get(), missing);
  v1::ImageChunk ignored;
  while (reader_missing->Read(&ignored)) {
  }
  const grpc::Status status = reader_missing->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(status.error_message().find("frame: 5"), std::string::npos) << status.error_message();
}

TEST_F(GrpcFrames, ABadRangeIsRefusedNamingItsField) {
  const std::string scene = upload_animated(stub());
  v1::SubmitJobRequest submit;
  *submit.mutable_job() = frame_job(scene, 3, 1, 24);
  v1::Job job;
  const grpc::Status inverted = stub().SubmitJob(call_context().get(), submit, &job);
  EXPECT_EQ(inverted.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(inverted.error_message().find("frames.end"), std::string::npos) << inverted.error_message();

  *submit.mutable_job() = frame_job(scene, 0, 1, 24);
  submit.mutable_job()->mutable_frames()->set_animation("walk");
  const grpc::Status unknown = stub().SubmitJob(call_context().get(), submit, &job);
  EXPECT_EQ(unknown.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(unknown.error_message().find("frames.animation"), std::string::npos) << unknown.error_message();
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
