// Every route of the HTTP API against the real dacrt-server: status codes, headers and bodies in the proto3 JSON
// mapping, scenes uploaded as a .glb and as a multipart .gltf, a job from submission to its three files, idempotent
// submission, cancellation, filters, methods, health and metrics.
#include <algorithm>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/http/shared_server_test.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

bool is_lower_hex(const std::string& text, size_t length) {
  return text.size() == length &&
         std::all_of(text.begin(), text.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

class HttpEndpoints : public SharedServerTest<HttpEndpoints> {
 public:
  static std::vector<std::string> server_arguments() { return {"--workers", "1"}; }
};

TEST_F(HttpEndpoints, HealthzAnswersOk) {
  const HttpReply reply = client().get("/healthz");
  ASSERT_EQ(reply.status, 200) << reply;
  EXPECT_EQ(reply.header("Content-Type"), "application/json");
  EXPECT_EQ(reply.json(), Json({{"status", "ok"}}));
}

TEST_F(HttpEndpoints, MethodsListTheThreeMethodsWithTheirDefaults) {
  const HttpReply reply = client().get("/v1/methods");
  ASSERT_EQ(reply.status, 200) << reply;
  const Json methods = reply.json()["methods"];
  std::set<std::string> names;
  for (const Json& method : methods) {
    names.insert(method["name"].get<std::string>());
    std::map<std::string, Json> parameters;
    for (const Json& p : method["parameters"]) parameters[p["name"].get<std::string>()] = p;
    ASSERT_TRUE(parameters.count("width")) << method.dump();
    EXPECT_EQ(parameters["width"]["defaultValue"], "512");
    EXPECT_EQ(parameters["width"]["minimum"], "1");
    EXPECT_EQ(parameters["spp"]["defaultValue"], "16");
    EXPECT_EQ(parameters["bounces"]["defaultValue"], "4");
    EXPECT_TRUE(parameters.count("sceneId") && parameters.count("camera") && parameters.count("environment"));
  }
  EXPECT_EQ(names, (std::set<std::string>{"afra", "ours", "embree"}));  // naive is for tests only
}

TEST_F(HttpEndpoints, SceneListStartsWithTheBuiltinCornellBox) {
  const HttpReply reply = client().get("/v1/scenes");
  ASSERT_EQ(reply.status, 200) << reply;
  const Json scenes = reply.json()["scenes"];
  ASSERT_TRUE(scenes.is_array() && !scenes.empty()) << reply;
  EXPECT_EQ(scenes[0]["id"], "cornell");
  EXPECT_EQ(scenes[0]["builtin"], true);
  EXPECT_EQ(scenes[0]["cameras"], 1);
  // uint64 fields are strings in the proto3 JSON mapping.
  EXPECT_TRUE(scenes[0]["triangles"].is_string());
  EXPECT_GT(std::stoll(scenes[0]["triangles"].get<std::string>()), 0);
  EXPECT_EQ(client().get("/v1/scenes/cornell").json(), scenes[0]);
}

TEST_F(HttpEndpoints, GlbUploadIsCreatedOnceThenFoundByContent) {
  HttpTestClient http = client();
  const std::string glb = testing::make_test_glb();
  const HttpReply first = http.post("/v1/scenes?name=quad_and_box.glb", glb, "model/gltf-binary");
  ASSERT_EQ(first.status, 201) << first;
  const Json scene = first.json();
  const std::string id = scene["id"];
  EXPECT_TRUE(is_lower_hex(id, 64)) << id;
  EXPECT_EQ(first.header("Location"), "/v1/scenes/" + id);
  EXPECT_EQ(scene["name"], "quad_and_box.glb");
  EXPECT_EQ(scene["builtin"], false);
  EXPECT_EQ(scene["triangles"], "14");  // floor quad (2) + box (12)
  EXPECT_EQ(scene["cameras"], 1);
  EXPECT_EQ(scene["lights"], 1);
  EXPECT_EQ(scene["sizeBytes"], std::to_string(glb.size()));
  EXPECT_DOUBLE_EQ(scene["bounds"]["min"]["y"].get<double>(), 0.0);
  EXPECT_FALSE(scene["effects"].empty());

  // The same bytes again, even under another content type: the stored scene, 200 instead of 201.
  const HttpReply again = http.post("/v1/scenes", glb, "application/octet-stream");
  ASSERT_EQ(again.status, 200) << again;
  EXPECT_EQ(again.json()["id"], id);

  const HttpReply got = http.get("/v1/scenes/" + id);
  ASSERT_EQ(got.status, 200) << got;
  EXPECT_EQ(got.json()["id"], id);
  EXPECT_EQ(got.json()["triangles"], "14");
  const Json listed = http.get("/v1/scenes").json()["scenes"];
  EXPECT_EQ(std::count_if(listed.begin(), listed.end(), [&](const Json& s) { return s["id"] == id; }), 1);
}

TEST_F(HttpEndpoints, MultipartGltfWithItsBufferIsStored) {
  HttpTestClient http = client();
  std::string bin;
  const std::string gltf = testing::make_test_gltf("geometry.bin", &bin);
  const HttpReply reply = http.post_multipart(
      "/v1/scenes", {{"scene", gltf, "scene.gltf", "model/gltf+json"},
                     {"buffer", bin, "geometry.bin", "application/octet-stream"}});
  ASSERT_EQ(reply.status, 201) << reply;
  const Json scene = reply.json();
  EXPECT_TRUE(is_lower_hex(scene["id"], 64));
  EXPECT_EQ(scene["triangles"], "14");
  EXPECT_EQ(scene["sizeBytes"], std::to_string(gltf.size() + bin.size()));
  EXPECT_NE(scene["id"], http.post("/v1/scenes", testing::make_test_glb(), "model/gltf-binary").json()["id"]);
}

TEST_F(HttpEndpoints, DeletedSceneIsGoneAndTheBuiltinOneCannotBeDeleted) {
  HttpTestClient http = client();
  std::string bin;
  const std::string gltf = testing::make_test_gltf("deleted.bin", &bin);
  const HttpReply upload = http.post_multipart(
      "/v1/scenes", {{"a", gltf, "deleted.gltf", ""}, {"b", bin, "deleted.bin", ""}});
  ASSERT_TRUE(upload.status == 201 || upload.status == 200) << upload;
  const std::string id = upload.json()["id"];
  const HttpReply deleted = http.del("/v1/scenes/" + id);
  EXPECT_EQ(deleted.status, 204) << deleted;
  EXPECT_TRUE(deleted.body.empty());
  EXPECT_TRUE(is_error(http.get("/v1/scenes/" + id), 404, "not_found"));
  EXPECT_TRUE(is_error(http.del("/v1/scenes/" + id), 404, "not_found"));
  EXPECT_TRUE(is_error(http.del("/v1/scenes/cornell"), 409, "conflict"));
  EXPECT_EQ(http.get("/v1/scenes/cornell").status, 200);
}

TEST_F(HttpEndpoints, JobRendersAndServesItsThreeFiles) {
  HttpTestClient http = client();
  const HttpReply submitted = http.post_json("/v1/jobs", {{"sceneId", "cornell"}, {"width", 32}, {"height", 24},
                                                          {"spp", 2}, {"bounces", 2}, {"seed", "42"}});
  ASSERT_EQ(submitted.status, 202) << submitted;
  const Json job = submitted.json();
  const std::string id = job["id"];
  EXPECT_TRUE(is_lower_hex(id, 32)) << id;
  EXPECT_EQ(submitted.header("Location"), "/v1/jobs/" + id);
  // Defaults filled in, 64-bit seed as a string.
  EXPECT_EQ(job["spec"]["method"], "ours");
  EXPECT_EQ(job["spec"]["seed"], "42");
  EXPECT_EQ(job["spec"]["aovs"], false);
  EXPECT_EQ(job["history"][0]["state"], "JOB_STATE_QUEUED");

  const Json done = wait_until_final(http, id);
  ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
  EXPECT_EQ(done["progress"]["fraction"], 1.0);
  EXPECT_EQ(done["attempts"], 1);
  EXPECT_GT(std::stoll(done["statistics"]["rays"].get<std::string>()), 32 * 24 * 2 - 1);
  EXPECT_FALSE(done["statistics"].contains("reportJson")) << "stats.json is the report; the Job does not carry it";
  EXPECT_GT(done["timings"]["renderMs"].get<double>(), 0.0);
  std::vector<std::string> states;
  for (const Json& change : done["history"]) states.push_back(change["state"]);
  EXPECT_EQ(states, (std::vector<std::string>{"JOB_STATE_QUEUED", "JOB_STATE_RUNNING", "JOB_STATE_SUCCEEDED"}));

  const HttpReply exr = http.get("/v1/jobs/" + id + "/image.exr");
  ASSERT_EQ(exr.status, 200) << exr;
  EXPECT_EQ(exr.header("Content-Type"), "image/x-exr");
  EXPECT_EQ(exr.header("Content-Length"), std::to_string(exr.body.size()));
  ASSERT_GE(exr.body.size(), 4u);
  EXPECT_EQ(exr.body.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));  // OpenEXR magic
  TemporaryFolder files;
  write_file(files.path() + "/image.exr", exr.body);
  const ImageRGBA image = read_image(files.path() + "/image.exr");
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 24);

  const HttpReply png = http.get("/v1/jobs/" + id + "/preview.png");
  ASSERT_EQ(png.status, 200) << png;
  EXPECT_EQ(png.header("Content-Type"), "image/png");
  EXPECT_EQ(png.header("Content-Length"), std::to_string(png.body.size()));
  EXPECT_EQ(png.body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));

  const HttpReply stats = http.get("/v1/jobs/" + id + "/stats.json");
  ASSERT_EQ(stats.status, 200) << stats;
  EXPECT_TRUE(stats.header("Content-Type").starts_with("application/json"));
  const Json report = stats.json();
  ASSERT_TRUE(report.is_object()) << stats.body.substr(0, 200);
  EXPECT_NE(stats.body.find("\"ours\""), std::string::npos);  // the report names the method
}

TEST_F(HttpEndpoints, PreviewTakesAViewTransformAndAnExposure) {
  HttpTestClient http = client();
  const HttpReply submitted = http.post_json("/v1/jobs", {{"sceneId", "cornell"}, {"width", 16}, {"height", 12},
                                                          {"spp", 2}, {"bounces", 2}});
  ASSERT_EQ(submitted.status, 202) << submitted;
  const std::string id = submitted.json()["id"];
  ASSERT_EQ(wait_until_final(http, id)["state"], "JOB_STATE_SUCCEEDED");
  const auto pixels = [&](const std::string& query) {
    const HttpReply png = http.get("/v1/jobs/" + id + "/preview.png" + query);
    EXPECT_EQ(png.status, 200) << query << " " << png;
    EXPECT_EQ(png.header("Content-Type"), "image/png");
    return read_image_from_memory(png.body.data(), png.body.size(), "preview.png").pixels;
  };
  const std::vector<float> stored = pixels("");
  // The stored preview is the standard view at exposure 0: made again with those, the same pixels.
  EXPECT_EQ(pixels("?view=standard"), stored);
  EXPECT_EQ(pixels("?exposure=0"), stored);
  EXPECT_NE(pixels("?view=reinhard"), stored);
  EXPECT_NE(pixels("?view=filmic&exposure=1"), stored);
  // 64 stops down, every colour channel is black; the preview stays opaque.
  const std::vector<float> dark = pixels("?exposure=-64");
  for (size_t i = 0; i < dark.size(); ++i) EXPECT_EQ(dark[i], i % 4 == 3 ? 1.f : 0.f) << i;
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/preview.png?view=agx"), 400, "invalid_argument"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/preview.png?exposure=bright"), 400, "invalid_argument"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/preview.png?exposure=65"), 400, "invalid_argument"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/preview.png?gamma=2"), 400, "invalid_argument"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/image.exr?view=filmic"), 400, "invalid_argument"));
}

TEST_F(HttpEndpoints, IdempotencyKeyReturnsTheSameJob) {
  HttpTestClient http = client();
  const Json spec = tiny_job();
  const HttpReply first = http.post_json("/v1/jobs", spec, {{"Idempotency-Key", "endpoint-test-key-1"}});
  ASSERT_EQ(first.status, 202) << first;
  const HttpReply repeat = http.post_json("/v1/jobs", spec, {{"Idempotency-Key", "endpoint-test-key-1"}});
  ASSERT_EQ(repeat.status, 200) << repeat;
  EXPECT_EQ(repeat.json()["id"], first.json()["id"]);
  EXPECT_EQ(repeat.header("Location"), first.header("Location"));
  Json other = spec;
  other["spp"] = 2;
  EXPECT_TRUE(is_error(http.post_json("/v1/jobs", other, {{"Idempotency-Key", "endpoint-test-key-1"}}), 409,
                       "conflict"));
  // The body's clientToken is the same idempotency key.
  Json with_token = spec;
  with_token["clientToken"] = "endpoint-test-key-1";
  const HttpReply by_token = http.post_json("/v1/jobs", with_token);
  EXPECT_EQ(by_token.status, 200) << by_token;
  EXPECT_EQ(by_token.json()["id"], first.json()["id"]);
  wait_until_final(http, first.json()["id"]);
}

TEST_F(HttpEndpoints, RunningJobIsCancellingAtOnceThenCancelledAndItsFilesAreNotReady) {
  HttpTestClient http = client();
  const Json job = submit_job(http, long_job());  // never ends by itself
  ASSERT_TRUE(job.is_object());
  const std::string id = job["id"];
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/image.exr"), 409, "not_ready"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/stats.json"), 409, "not_ready"));
  ASSERT_EQ(wait_until_started(http, id)["state"], "JOB_STATE_RUNNING");

  // The answer does not wait for the render: 200 with the request recorded.
  const HttpReply cancelled = http.send("POST", "/v1/jobs/" + id + ":cancel");
  ASSERT_EQ(cancelled.status, 200) << cancelled;
  const Json answer = cancelled.json();
  EXPECT_EQ(answer["state"], "JOB_STATE_CANCELLING");
  ASSERT_FALSE(answer["history"].empty());
  EXPECT_EQ(answer["history"].back()["state"], "JOB_STATE_CANCELLING");
  EXPECT_EQ(answer["history"].back()["reason"], "cancel requested by the client");
  // Cancelling or (by now perhaps) cancelled: never served.
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/preview.png"), 409, "not_ready"));

  const Json done = wait_until_final(http, id);
  ASSERT_EQ(done["state"], "JOB_STATE_CANCELLED") << done.dump();
  EXPECT_EQ(done["history"].back()["reason"], "cancelled by the client");
  std::vector<std::string> states;
  for (const Json& change : done["history"]) states.push_back(change["state"]);
  EXPECT_EQ(states, (std::vector<std::string>{"JOB_STATE_QUEUED", "JOB_STATE_RUNNING", "JOB_STATE_CANCELLING",
                                              "JOB_STATE_CANCELLED"}));
  EXPECT_TRUE(is_error(http.send("POST", "/v1/jobs/" + id + ":cancel"), 409, "conflict"));
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + id + "/image.exr"), 409, "not_ready"));
}

TEST_F(HttpEndpoints, JobListFiltersByStateAndLimitNewestFirst) {
  HttpTestClient http = client();
  const Json a = submit_job(http, tiny_job());
  const Json b = submit_job(http, tiny_job());
  ASSERT_TRUE(a.is_object() && b.is_object());
  wait_until_final(http, a["id"]);
  wait_until_final(http, b["id"]);
  const Json newest = http.get("/v1/jobs?limit=2").json()["jobs"];
  ASSERT_EQ(newest.size(), 2u);
  EXPECT_EQ(newest[0]["id"], b["id"]);
  EXPECT_EQ(newest[1]["id"], a["id"]);

  const Json all = http.get("/v1/jobs").json()["jobs"];
  for (const std::string state :
       {"succeeded", "JOB_STATE_SUCCEEDED", "cancelled", "running", "cancelling", "JOB_STATE_CANCELLING"}) {
    const HttpReply filtered = http.get("/v1/jobs?state=" + state);
    ASSERT_EQ(filtered.status, 200) << filtered;
    const std::string full = state.starts_with("JOB_") ? state : "JOB_STATE_" + [&] {
      std::string upper = state;
      for (char& c : upper) c = char(std::toupper(c));
      return upper;
    }();
    const size_t expected = size_t(std::count_if(all.begin(), all.end(), [&](const Json& j) {
      return j["state"] == full;
    }));
    const Json jobs = filtered.json()["jobs"];
    EXPECT_EQ(jobs.size(), expected) << state;
    for (const Json& j : jobs) EXPECT_EQ(j["state"], full);
  }
  EXPECT_EQ(http.get("/v1/jobs?state=succeeded&limit=1").json()["jobs"].size(), 1u);
}

TEST_F(HttpEndpoints, MetricsAreInThePrometheusTextFormat) {
  HttpTestClient http = client();
  http.get("/healthz");
  const HttpReply reply = http.get("/metrics");
  ASSERT_EQ(reply.status, 200) << reply;
  EXPECT_TRUE(reply.header("Content-Type").starts_with("text/plain; version=0.0.4")) << reply.header("Content-Type");
  EXPECT_NE(reply.body.find("# TYPE dacrt_jobs gauge"), std::string::npos);
  EXPECT_NE(reply.body.find("dacrt_jobs{state=\"succeeded\"}"), std::string::npos);
  // Every answer is counted: the /healthz just before at least.
  const std::regex requests(R"(dacrt_requests_total\{[^}]*transport="http"[^}]*\} ([0-9]+))");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(reply.body, match, requests)) << reply.body;
  EXPECT_GE(std::stoll(match[1].str()), 1);
}

TEST_F(HttpEndpoints, UnknownRouteIs404AndWrongMethodIs405WithAllow) {
  HttpTestClient http = client();
  EXPECT_TRUE(is_error(http.get("/v2/jobs"), 404, "not_found", ""));
  EXPECT_TRUE(is_error(http.get("/index.html"), 404, "not_found", ""));  // the viewer is at /, nowhere else
  EXPECT_TRUE(is_error(http.get("/viewer/none.js"), 404, "not_found", ""));
  const HttpReply wrong = http.send("PUT", "/v1/jobs");
  EXPECT_TRUE(is_error(wrong, 405, "method_not_allowed", ""));
  EXPECT_EQ(wrong.header("Allow"), "POST, GET");
  const HttpReply on_file = http.send("POST", "/v1/jobs/00000000000000000000000000000000/image.exr");
  EXPECT_TRUE(is_error(on_file, 405, "method_not_allowed"));
  EXPECT_EQ(on_file.header("Allow"), "GET");
}

}  // namespace
}  // namespace dacrt::server::http_testing
