// Frame jobs over HTTP (RenderJob.frames): every frame of the range rendered at its time with the dacrt/frame,
// dacrt/animationTime and dacrt/animation attributes dacrt-render --frames writes, served at
// /v1/jobs/{id}/frames/{n}/...; the job's own files for a sequence; progress over frames; a cancel mid-sequence
// that keeps the finished frames; and every bad range refused naming its field, losing nothing accepted before.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tests/server/http/frame_test_support.h"
#include "tests/server/http/shared_server_test.h"

namespace dacrt::server::http_testing {
namespace {

using testing::TemporaryFolder;

class HttpFrames : public SharedServerTest<HttpFrames> {
 public:
  static std::vector<std::string> server_arguments() { return {"--workers", "1", "--threads-per-job", "1"}; }
};

TEST_F(HttpFrames, EveryFrameOfTheRangeIsRenderedAtItsTimeWithItsMetadata) {
  HttpTestClient http = client();
  const std::string scene = upload_animated_scene(http);
  const Json submitted =
      submit_job(http, frame_job(scene, {{"start", 2}, {"end", 6}, {"step", 2}, {"fps", 1}, {"animation", "hop"}}));
  ASSERT_TRUE(submitted.is_object());
  EXPECT_EQ(submitted["spec"]["frames"]["step"], 2);
  const std::string id = submitted["id"];
  const Json job = wait_until_final(http, id);
  ASSERT_EQ(job["state"], "JOB_STATE_SUCCEEDED") << job.dump();
  EXPECT_EQ(finished_frames(job), (std::vector<int>{2, 4, 6}));
  EXPECT_EQ(job["progress"]["framesDone"], 3);
  EXPECT_EQ(job["progress"]["framesTotal"], 3);
  EXPECT_EQ(job["progress"]["fraction"], 1.0);
  for (const Json& f : job["finishedFrames"]) {
    EXPECT_EQ(f["attempt"], 1);
    EXPECT_DOUBLE_EQ(f["animationTime"].get<double>(), f["frame"].get<double>());  // frame n at n / 1 fps
  }

  TemporaryFolder folder;
  std::vector<ImageRGBA> images;
  for (const int frame : {2, 4, 6}) {
    const HttpReply exr = http.get(frame_route(id, frame, "image.exr"));
    ASSERT_EQ(exr.status, 200) << exr;
    EXPECT_EQ(exr.header("Content-Type"), "image/x-exr");
    const ImageMetadata metadata = exr_metadata(exr.body, folder.path());
    EXPECT_EQ(attribute(metadata.ints, "dacrt/frame", -1), frame);
    EXPECT_FLOAT_EQ(attribute(metadata.floats, "dacrt/animationTime", -1.f), float(frame));
    EXPECT_EQ(attribute(metadata.strings, "dacrt/animation", std::string()), "1 'hop'");
    EXPECT_EQ(attribute(metadata.strings, "dacrt/sceneHash", std::string()), "sha256:" + scene);
    images.push_back(read_image(folder.path() + "/downloaded.exr"));

    const HttpReply stats = http.get(frame_route(id, frame, "stats.json"));
    ASSERT_EQ(stats.status, 200) << stats;
    EXPECT_TRUE(stats.json().is_object()) << stats;
    const HttpReply png = http.get(frame_route(id, frame, "preview.png"));
    ASSERT_EQ(png.status, 200) << png;
    EXPECT_TRUE(png.body.starts_with("\x89PNG")) << png;
    // Another view of the frame is made from the frame's own EXR.
    EXPECT_EQ(http.get(frame_route(id, frame, "preview.png") + "?exposure=1").status, 200);
  }
  // The box hops: the frames differ (the same scene, camera and seed otherwise).
  EXPECT_NE(images[0].pixels, images[2].pixels);

  // The job's image and statistics are its last frame's; its preview is the sequence's animated GIF.
  EXPECT_EQ(http.get("/v1/jobs/" + id + "/image.exr").body, http.get(frame_route(id, 6, "image.exr")).body);
  EXPECT_EQ(http.get("/v1/jobs/" + id + "/stats.json").body, http.get(frame_route(id, 6, "stats.json")).body);
  const HttpReply gif = http.get("/v1/jobs/" + id + "/preview.png");
  ASSERT_EQ(gif.status, 200) << gif;
  EXPECT_EQ(gif.header("Content-Type"), "image/gif");
  EXPECT_TRUE(gif.body.starts_with("GIF8")) << gif.body.substr(0, 8);

  // A frame outside the range, or between its steps: 404 naming the frame.
  for (const int frame : {3, 8, 0}) {
    const HttpReply missing = http.get(frame_route(id, frame, "image.exr"));
    EXPECT_TRUE(is_error(missing, 404, "not_found", "frame")) << frame;
    EXPECT_NE(missing.body.find(std::to_string(frame)), std::string::npos) << missing;
  }
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/frames/x1/image.exr"), 404, "not_found", "frame"));
}

TEST_F(HttpFrames, AJobWithoutFramesIsAsBeforeAndHasNoFrameRoutes) {
  HttpTestClient http = client();
  const Json job = submit_job(http, tiny_job());
  ASSERT_TRUE(job.is_object());
  EXPECT_FALSE(job["spec"].contains("frames"));
  const Json done = wait_until_final(http, job["id"]);
  ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_FALSE(done.contains("finishedFrames") && !done["finishedFrames"].empty());
  EXPECT_EQ(done["progress"].value("framesTotal", 0), 0);
  EXPECT_EQ(http.get("/v1/jobs/" + done["id"].get<std::string>() + "/preview.png").header("Content-Type"), "image/png");
  const HttpReply frame = http.get(frame_route(done["id"], 0, "image.exr"));
  EXPECT_TRUE(is_error(frame, 404, "not_found", "frame")) << frame;
}

TEST_F(HttpFrames, BadRangesAreRefusedNamingTheFieldAndLoseNothingAccepted) {
  HttpTestClient http = client();
  const std::string scene = upload_animated_scene(http);  // 10 s: frames 0-10 at 1 fps
  const HttpReply still = http.post("/v1/scenes?name=still.glb", testing::make_test_glb(), "model/gltf-binary");
  ASSERT_TRUE(still.status == 200 || still.status == 201) << still;
  const std::string still_id = still.json()["id"];
  const Json accepted = submit_job(http, frame_job(scene, {{"start", 0}, {"end", 1}, {"fps", 1}}));
  ASSERT_TRUE(accepted.is_object());

  const Json reference_job = submit_job(http, tiny_job());
  const struct {
    Json job;
    std::string field, says;
  } cases[] = {
      {frame_job(scene, {{"start", -1}, {"end", 2}, {"fps", 1}}), "frames.start", "negative"},
      {frame_job(scene, {{"start", 5}, {"end", 2}, {"fps", 1}}), "frames.end", "inverted"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"step", 0}, {"fps", 1}}), "frames.step", "at least 1"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"step", -3}, {"fps", 1}}), "frames.step", "at least 1"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"fps", 0}}), "frames.fps", "outside"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"fps", -24}}), "frames.fps", "outside"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"fps", "Infinity"}}), "frames.fps", "outside"},
      {frame_job(scene, {{"start", 0}, {"end", 11}, {"fps", 1}}), "frames.end", "past the end of animation 0 'slide'"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"fps", 1}, {"animation", "run"}}), "frames.animation",
       "no animation 'run' (the file has 0 'slide', 1 'hop')"},
      {frame_job(scene, {{"start", 0}, {"end", 2}, {"fps", 1}, {"animation", "7"}}), "frames.animation",
       "no animation '7'"},
      {frame_job("cornell", {{"start", 0}, {"end", 2}}), "frames", "has no animation"},
      {frame_job(still_id, {{"start", 0}, {"end", 2}}), "frames", "has no animation"},
      {frame_job(scene, {{"start", 0}, {"end", 200000}, {"fps", 1}}), "frames", "at most"},
  };
  for (const auto& c : cases) {
    const HttpReply reply = http.post_json("/v1/jobs", c.job);
    EXPECT_TRUE(is_error(reply, 400, "invalid_argument", c.field)) << c.job.dump();
    EXPECT_NE(reply.body.find(c.says), std::string::npos) << c.job.dump() << " -> " << reply;
  }
  Json with_reference = frame_job(scene, {{"start", 0}, {"end", 1}, {"fps", 1}});
  with_reference["referenceJobId"] = reference_job["id"];
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", with_reference), 400, "invalid_argument", "referenceJobId"));

  // The job accepted before the refusals runs to its end.
  const Json done = wait_until_final(http, accepted["id"]);
  EXPECT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
  EXPECT_EQ(finished_frames(done), (std::vector<int>{0, 1}));
}

TEST_F(HttpFrames, ACancelMidSequenceStopsItAndKeepsTheFinishedFrames) {
  HttpTestClient http = client();
  const std::string scene = upload_animated_scene(http);
  // 1000 frames of milliseconds each: far more than can finish between seeing two done and the cancel.
  const std::string id = sequence_two_frames_in(http, scene, 999);
  ASSERT_FALSE(id.empty());

  const HttpReply cancel = http.cancel(id);
  ASSERT_EQ(cancel.status, 200) << cancel;
  const Json cancelled = wait_until_final(http, id);
  ASSERT_EQ(cancelled["state"], "JOB_STATE_CANCELLED") << cancelled.dump();
  const std::vector<int> kept = finished_frames(cancelled);
  ASSERT_GE(kept.size(), 2u);
  ASSERT_LT(kept.size(), 1000u);
  for (size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], int(i));  // in order, from the first

  // The finished frames stay downloadable with their metadata; the next one was never finished.
  TemporaryFolder folder;
  for (const int frame : {kept.front(), kept.back()}) {
    const HttpReply exr = http.get(frame_route(id, frame, "image.exr"));
    ASSERT_EQ(exr.status, 200) << exr;
    EXPECT_EQ(attribute(exr_metadata(exr.body, folder.path()).ints, "dacrt/frame", -1), frame);
    EXPECT_EQ(http.get(frame_route(id, frame, "stats.json")).status, 200);
  }
  const HttpReply next = http.get(frame_route(id, kept.back() + 1, "image.exr"));
  EXPECT_TRUE(is_error(next, 404, "not_found", "frame")) << next;
  EXPECT_NE(next.body.find("has not finished"), std::string::npos) << next;
  // The sequence's own files exist only for a sequence that succeeded.
  EXPECT_NE(http.get("/v1/jobs/" + id + "/preview.png").status, 200);
}

TEST_F(HttpFrames, ARequeueAfterACancelGoesOnFromTheFirstUnfinishedFrame) {
  HttpTestClient http = client();
  const std::string scene = upload_animated_scene(http);
  const std::string id = sequence_two_frames_in(http, scene, 299);
  ASSERT_FALSE(id.empty());
  ASSERT_EQ(http.cancel(id).status, 200);
  const Json cancelled = wait_until_final(http, id);
  ASSERT_EQ(cancelled["state"], "JOB_STATE_CANCELLED") << cancelled.dump();
  const size_t kept = finished_frames(cancelled).size();
  const std::string first_stats = http.get(frame_route(id, 0, "stats.json")).body;

  const HttpReply requeued = http.send("POST", "/v1/jobs/" + id + ":requeue");
  ASSERT_EQ(requeued.status, 200) << requeued;
  const Json done = wait_until_final(http, id);
  ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
  const std::vector<int> frames = finished_frames(done);
  ASSERT_EQ(frames.size(), 300u);
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i], int(i));
    EXPECT_EQ(done["finishedFrames"][i]["attempt"], i < kept ? 1 : 2) << i;
  }
  EXPECT_EQ(http.get(frame_route(id, 0, "stats.json")).body, first_stats);  // not written again
  EXPECT_EQ(http.get("/v1/jobs/" + id + "/preview.png").header("Content-Type"), "image/gif");
}

}  // namespace
}  // namespace dacrt::server::http_testing
