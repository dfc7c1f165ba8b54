#pragma once
// What the frame-job tests share (RenderJob.frames over HTTP): the animated test scene uploaded, a frame job's
// JSON, a frame's files downloaded, and a downloaded EXR's dacrt/* attributes.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {

/// Uploads make_animated_test_glb(seconds) and returns its scene id ("" after a failed assertion).
inline std::string upload_animated_scene(HttpTestClient& http, double seconds = 10.0) {
  const HttpReply reply = http.post("/v1/scenes?name=animated.glb", testing::make_animated_test_glb(seconds),
                                    "model/gltf-binary");
  EXPECT_TRUE(reply.status == 200 || reply.status == 201) << reply;
  return reply.json().value("id", "");
}

/// 16 x 16 at 1 sample, 1 bounce, one thread: milliseconds a frame.
inline Json frame_job(const std::string& scene_id, const Json& frames) {
  return {{"sceneId", scene_id}, {"width", 16}, {"height", 16}, {"spp", 1}, {"bounces", 1}, {"threads", 1},
          {"frames", frames}};
}

/// The frame numbers of a Job's finishedFrames, in its order.
inline std::vector<int> finished_frames(const Json& job) {
  std::vector<int> frames;
  for (const Json& f : job.value("finishedFrames", Json::array())) frames.push_back(f.value("frame", -1));
  return frames;
}

/// Polls the job until `count` of its frames are finished (or it has ended); returns it then.
inline Json wait_for_finished_frames(HttpTestClient& http, const std::string& id, size_t count) {
  return wait_until(http, id, [count](const Json& j) {
    return is_final_state(j.value("state", "")) || finished_frames(j).size() >= count;
  });
}

/// Submits a sequence of frames 0..last at 100 fps (milliseconds a frame) and waits until two are finished: the
/// job is then far from its end (hundreds of frames), whatever the machine's speed. Its id ("" on failure).
inline std::string sequence_two_frames_in(HttpTestClient& http, const std::string& scene, int last) {
  const Json job = submit_job(http, frame_job(scene, {{"start", 0}, {"end", last}, {"fps", 100}}));
  if (!job.is_object()) return "";
  const Json running = wait_for_finished_frames(http, job["id"], 2);
  EXPECT_EQ(running["state"], "JOB_STATE_RUNNING") << running.dump();
  EXPECT_EQ(running["progress"]["framesTotal"], last + 1);
  EXPECT_GE(running["progress"]["framesDone"], 2);
  EXPECT_GT(running["progress"]["fraction"].get<double>(), 0.0);
  return running["state"] == "JOB_STATE_RUNNING" ? job["id"].get<std::string>() : "";
}

inline std::string frame_route(const std::string& job_id, int frame, const std::string& file) {
  return "/v1/jobs/" + job_id + "/frames/" + std::to_string(frame) + "/" + file;
}

/// The attributes of an EXR downloaded as `bytes` (written to a file under `folder` for the reader).
inline ImageMetadata exr_metadata(const std::string& bytes, const std::string& folder) {
  const std::string path = folder + "/downloaded.exr";
  write_file(path, bytes);
  return read_image_metadata(path);
}

/// The attribute `key` of one kind (strings, ints, floats) of `metadata`, or `fallback`.
template <typename T>
T attribute(const std::vector<std::pair<std::string, T>>& values, const std::string& key, T fallback) {
  for (const auto& [k, v] : values) {
    if (k == key) return v;
  }
  return fallback;
}

/// The value of an unlabelled counter in GET /metrics ("" when absent).
inline double metric_value(HttpTestClient& http, const std::string& name) {
  const std::string text = http.get("/metrics").body;
  const size_t at = text.find("\n" + name + " ");
  if (at == std::string::npos) return -1.0;
  return std::stod(text.substr(at + name.size() + 2));
}

}  // namespace dacrt::server::http_testing
