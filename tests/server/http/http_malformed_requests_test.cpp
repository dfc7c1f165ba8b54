// Hundreds of malformed requests and scenes, generated in tables: broken JSON, values of the wrong type, huge and
// negative numbers, unknown render methods and fields, truncated and corrupted .glb files, wrong content types,
// ../ in file names, bad and unknown ids, wrong HTTP methods, bad query parameters, oversize bodies and broken
// HTTP. Each must be answered 4xx with the service's error body (code and message, and the field where one is
// at fault); afterwards the server is still healthy and still lists exactly what it accepted before.
#include <cstring>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

/// One malformed request and the answer it must get.
struct BadRequest {
  std::string name;
  std::string method = "POST";
  std::string path = "/v1/jobs";
  std::string body;
  std::string content_type = "application/json";
  httplib::Headers headers;
  std::string raw;  ///< non-empty: these bytes are sent on a socket instead (requests no client library sends)
  httplib::MultipartFormDataItems parts;  ///< non-empty: a multipart/form-data POST of these
  int status = 400;
  std::string code = "invalid_argument";
  std::optional<std::string> field;  ///< checked when set ("" = the error names no field)
};

const std::string kZeroJobId(32, '0');
const std::string kZeroSceneId(64, '0');

/// A job body that is valid except for what a case changes: a tiny render with a camera pose of its own.
Json valid_job() {
  Json job = tiny_job();
  job["camera"] = {{"pose",
                    {{"eye", {{"x", 0}, {"y", 1}, {"z", 3.5}}},
                     {"target", {{"x", 0}, {"y", 1}, {"z", 0}}},
                     {"up", {{"x", 0}, {"y", 1}, {"z", 0}}},
                     {"fovYDegrees", 45}}}};
  job["environment"] = {{"radiance", {{"x", 0.1}, {"y", 0.1}, {"z", 0.1}}}};
  return job;
}

/// `job` with the value at a dotted path replaced (objects on the way are created).
Json with(Json job, const std::string& path, const Json& value) {
  Json* node = &job;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      (*node)[key] = value;
      return job;
    }
    if (!(*node)[key].is_object()) (*node)[key] = Json::object();
    node = &(*node)[key];
    start = dot + 1;
  }
}

/// The camera oneof holds the pose in valid_job(); a case about camera.index must not also set it.
Json without_pose(Json job) {
  job.erase("camera");
  return job;
}

BadRequest job_body(std::string name, std::string body, std::optional<std::string> field, int status = 400,
                    std::string code = "invalid_argument") {
  BadRequest r;
  r.name = std::move(name);
  r.body = std::move(body);
  r.field = std::move(field);
  r.status = status;
  r.code = std::move(code);
  return r;
}

void add_broken_json(std::vector<BadRequest>& cases) {
  const std::vector<std::string> bodies = {
      "", "{", "}", "[", "]", " ", "{\"sceneId\":", "{\"sceneId\":\"cornell\"", "{sceneId:\"cornell\"}",
      "{'sceneId':'cornell'}", "{\"sceneId\":\"cornell\",}", "{,}", "{}x", "{} {}", "{\"width\":NaN}",
      "{\"width\":Infinity}", "/*c*/{}", "{\"width\":01}", "{\"width\":1.}", "{\"width\":.5}", "{\"width\":+1}",
      "{\"width\":0x10}", "{\"sceneId\":\"a\\qb\"}", "{\"sceneId\":\"\\ud800\"}", "{\"sceneId\":\"\xff\xfe\"}",
      std::string("{\"sceneId\":\"a\0b\"}", 17), "{\"sceneId\":\"tab\there\"}", "null", "true", "42",
      "\"cornell\"", "[]", "[{\"sceneId\":\"cornell\"}]", std::string(5000, '[') + std::string(5000, ']'),
      "{\"sceneId\":\"cornell\"}}", "\x01\x02\x03"};
  for (size_t i = 0; i < bodies.size(); ++i) {
    cases.push_back(job_body("broken JSON #" + std::to_string(i) + " " + bodies[i].substr(0, 30), bodies[i], ""));
  }
  cases.push_back(job_body("duplicate key", R"({"sceneId":"cornell","sceneId":"cornell"})", "sceneId"));
  cases.push_back(job_body("duplicate nested key", R"({"sceneId":"cornell","camera":{"index":0,"index":0}})",
                           "camera.index"));
  cases.push_back(job_body("empty object: no sceneId", "{}", "sceneId"));
}

void add_wrong_types(std::vector<BadRequest>& cases) {
  const Json base = valid_job();
  const auto add = [&](const std::string& field, const std::vector<Json>& values, const Json& job) {
    for (const Json& value : values) {
      cases.push_back(job_body("wrong type " + field + "=" + value.dump(), with(job, field, value).dump(), field));
    }
  };
  const std::vector<Json> not_integers = {true, "abc", Json::array({1}), Json({{"v", 1}}), 1.5, "1.5"};
  for (const char* field : {"width", "height", "spp", "bounces", "threads", "seed"}) add(field, not_integers, base);
  add("camera.index", not_integers, without_pose(base));
  for (const char* field : {"sceneId", "method", "clientToken"}) {
    add(field, {5, true, Json::array(), Json::object(), 1.5}, base);
  }
  add("aovs", {"true", "yes", 1, 0, Json::array(), Json::object(), "false"}, base);
  for (const char* field : {"camera", "environment", "camera.pose", "camera.pose.eye", "camera.pose.up",
                            "environment.radiance"}) {
    add(field, {1, "x", Json::array(), true}, base);
  }
  for (const char* field : {"camera.pose.eye.x", "camera.pose.target.z", "camera.pose.fovYDegrees",
                            "environment.radiance.y"}) {
    add(field, {true, Json::array(), Json::object(), "abc"}, base);
  }
  add("name", {5, true, Json::array(), Json::object(), 1.5}, base);
  add("priority", not_integers, base);
  add("labels", {1, "x", Json::array(), true, Json({{"shot", 5}}), Json({{"shot", Json::object()}})}, base);
  // Not one field's type but the oneof: both members of camera (the message is the API's, not protobuf's).
  cases.push_back(job_body("camera with index and pose", with(base, "camera.index", 0).dump(), "camera"));
  for (const char* field : {"width", "seed", "camera", "camera.pose.eye", "environment.radiance.z", "name"}) {
    cases.push_back(job_body("null " + std::string(field), with(base, field, nullptr).dump(), field));
  }
}

void add_out_of_range(std::vector<BadRequest>& cases) {
  const Json base = valid_job();
  const auto add = [&](const std::string& field, const std::vector<Json>& values, const Json& job, int status = 400,
                       const std::string& code = "invalid_argument") {
    for (const Json& value : values) {
      cases.push_back(
          job_body("out of range " + field + "=" + value.dump(), with(job, field, value).dump(), field, status, code));
    }
  };
  add("width", {0, -1, -2147483648LL, 2147483648LL, 1e20, 8193, 1e100}, base);
  add("height", {0, -5, 8193, 4294967296LL}, base);
  add("spp", {0, -1, 65537, 1e9}, base);
  add("bounces", {-1, 33, 1000000}, base);
  add("threads", {-1, 100000}, base);
  add("seed", {-1, "18446744073709551616", 1e30, "-5", "007", "+7", " 7", ""}, base);
  add("camera.index", {-1, -2147483648LL}, without_pose(base));
  add("camera.index", {1, 1000}, without_pose(base), 404, "not_found");  // the Cornell box has one camera
  add("method", {"foo", "naive", "", "OURS", "afra ", "embree2", "../ours", "afra,ours"}, base);
  add("sceneId", {"", "../../etc/passwd", "CORNELL", "a b", std::string(65, 'a')}, base);
  add("sceneId", {kZeroSceneId}, base, 404, "not_found");
  add("clientToken", {std::string(129, 'k'), "tab\there", "bell\x07"}, base);
  // (0 is not among them: fovYDegrees has no presence in proto3, so 0 means "the default, 45".)
  add("camera.pose.fovYDegrees", {180, -10, 1e308, "NaN", "-Infinity"}, base);
  add("environment.radiance.x", {-1, 1e7, "NaN", "Infinity", "-Infinity"}, base);
  add("camera.pose.eye.x", {"NaN", "Infinity", 1e300}, base);
  add("name", {std::string(129, 'n'), "line\nbreak"}, base);
  add("priority", {101, -101, 2147483648LL}, base);
  add("labels", {Json({{"Shot", "1"}}), Json({{"1st", "1"}}), Json({{"", "1"}}), Json({{std::string(64, 'k'), "1"}})},
      base);
  add("labels.shot", {Json(std::string(64, 'v')), Json("a\tb")}, with(base, "labels", Json::object()));
  cases.push_back(job_body("environment.auto with a radiance, even a zero one",
                           with(base, "environment", {{"radiance", {{"x", 0}, {"y", 0}, {"z", 0}}}, {"auto", true}}).dump(),
                           "environment.auto"));
  cases.push_back(job_body("eye equals target",
                           with(base, "camera.pose.target", base["camera"]["pose"]["eye"]).dump(), "camera.pose.target"));
  cases.push_back(job_body("up parallel to the view",
                           with(base, "camera.pose.up", {{"x", 0}, {"y", 0}, {"z", -2}}).dump(), "camera.pose.up"));
  cases.push_back(
      job_body("up zero", with(base, "camera.pose.up", {{"x", 0}, {"y", 0}, {"z", 0}}).dump(), "camera.pose.up"));
  Json huge = base;
  huge["width"] = 8192;
  huge["height"] = 8192;
  huge["spp"] = 65536;
  cases.push_back(job_body("width x height x spp over the limit", huge.dump(), "spp"));
}

void add_unknown_fields(std::vector<BadRequest>& cases) {
  const Json base = valid_job();
  for (const char* field : {"foo", "Width", "scene", "sceneID", "SceneId", "id", "state", "spec", "progress",
                            "camera.fov", "camera.pose.eye.w", "camera.pose.position", "environment.color",
                            "environment.radiance.r", "camera.pose.fov"}) {
    cases.push_back(job_body(std::string("unknown field ") + field, with(base, field, 1).dump(), field));
  }
}

void add_job_headers_and_types(std::vector<BadRequest>& cases) {
  const std::string body = tiny_job().dump();
  for (const char* type : {"text/plain", "application/xml", "multipart/form-data", "application/jsonx",
                           "application/x-www-form-urlencoded", "application", "json"}) {
    BadRequest r = job_body(std::string("job as ") + type, body, "", 415, "unsupported_media_type");
    r.content_type = type;
    cases.push_back(r);
  }
  BadRequest untyped = job_body("job without Content-Type", "", "", 415, "unsupported_media_type");
  untyped.raw = "POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  cases.push_back(untyped);

  BadRequest long_key = job_body("Idempotency-Key of 129 characters", body, "clientToken");
  long_key.headers = {{"Idempotency-Key", std::string(129, 'k')}};
  cases.push_back(long_key);
  Json with_token = tiny_job();
  with_token["clientToken"] = "one";
  BadRequest differing = job_body("Idempotency-Key differs from clientToken", with_token.dump(), "clientToken");
  differing.headers = {{"Idempotency-Key", "two"}};
  cases.push_back(differing);
  BadRequest two_keys = job_body("two Idempotency-Keys", body, "Idempotency-Key");
  two_keys.headers = {{"Idempotency-Key", "a"}, {"Idempotency-Key", "b"}};
  cases.push_back(two_keys);
  BadRequest param = job_body("query parameter on POST /v1/jobs", body, "dryRun");
  param.path = "/v1/jobs?dryRun=1";
  cases.push_back(param);
}

BadRequest upload(std::string name, std::string body, std::string content_type = "model/gltf-binary",
                  std::string path = "/v1/scenes") {
  BadRequest r;
  r.name = std::move(name);
  r.path = std::move(path);
  r.body = std::move(body);
  r.content_type = std::move(content_type);
  return r;
}

uint32_t read_u32(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}
std::string with_u32(std::string bytes, size_t at, uint32_t value) {
  std::memcpy(bytes.data() + at, &value, 4);
  return bytes;
}

void add_broken_scenes(std::vector<BadRequest>& cases) {
  const std::string glb = testing::make_test_glb();
  const size_t json_length = read_u32(glb, 12);
  const size_t bin_header = 20 + json_length;
  for (const size_t length : {size_t(1), size_t(4), size_t(8), size_t(11), size_t(12), size_t(16), size_t(19),
                              size_t(20), size_t(21), size_t(50), size_t(100), json_length / 2, bin_header,
                              bin_header + 8, glb.size() / 2, glb.size() - 8, glb.size() - 1}) {
    cases.push_back(upload("glb cut to " + std::to_string(length) + " of " + std::to_string(glb.size()) + " bytes",
                           glb.substr(0, length)));
  }
  // Flipped bytes in the header, the chunk headers and the JSON chunk (any flipped ASCII byte is invalid UTF-8
  // or breaks the JSON). The binary chunk is left alone: a flipped vertex coordinate is still a scene.
  std::vector<size_t> positions = {0, 1, 2, 3, 4, 7, 8, 11, 12, 13, 15, 16, 17, 18, 19, 20, 21, 25, 30, 40, 60,
                                    100, 20 + json_length / 2, 20 + json_length - 1, bin_header + 4, bin_header + 7};
  for (const size_t at : positions) {
    std::string corrupted = glb;
    corrupted[at] = char(corrupted[at] ^ 0xff);
    cases.push_back(upload("glb with byte " + std::to_string(at) + " flipped", corrupted));
  }
  cases.push_back(upload("glb version 1", with_u32(glb, 4, 1)));
  cases.push_back(upload("glb version 3", with_u32(glb, 4, 3)));
  cases.push_back(upload("glb length too long", with_u32(glb, 8, uint32_t(glb.size() + 100))));
  cases.push_back(upload("glb length too short", with_u32(glb, 8, 24)));
  cases.push_back(upload("glb JSON chunk longer than the file", with_u32(glb, 12, 0x7ffffff0)));
  cases.push_back(upload("glb BIN chunk longer than the file", with_u32(glb, bin_header, 0x7ffffff0)));
  cases.push_back(upload("glb JSON chunk length zero", with_u32(glb, 12, 0)));
  std::string bad_accessor = glb;
  const size_t component = bad_accessor.find("\"componentType\":5126");
  bad_accessor.replace(component, 20, "\"componentType\":9999");
  cases.push_back(upload("glb with an unknown component type", bad_accessor));
  std::string no_asset = glb;
  no_asset.replace(no_asset.find("\"asset\""), 7, "\"assex\"");
  cases.push_back(upload("glb without asset", no_asset));
  for (const std::string& junk : std::vector<std::string>{std::string("hello"), std::string(1000, '\0'), std::string("\x89PNG\r\n\x1a\n"),
                                  tiny_job().dump()}) {
    cases.push_back(upload("not a glb: " + std::to_string(junk.size()) + " bytes", junk));
  }
  cases.push_back(upload("empty glb body", ""));

  for (const char* type : {"text/plain", "application/json", "image/png", "application/gltf", "model/gltf",
                           "multipart/mixed", "model/obj"}) {
    BadRequest r = upload(std::string("scene as ") + type, glb, type);
    r.status = 415;
    r.code = "unsupported_media_type";
    cases.push_back(r);
  }
  BadRequest untyped = upload("scene without Content-Type", "", "");
  untyped.raw = "POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Length: 4\r\n\r\nglTF";
  untyped.status = 415;
  untyped.code = "unsupported_media_type";
  cases.push_back(untyped);

  // ?name= is the scene's name (printable, at most 128 bytes), never a path: "../x.glb" is a valid, if odd, name.
  for (const std::string& name : std::vector<std::string>{"", "x%00.glb", "%0d%0aSet-Cookie:x.glb", "tab%09.glb",
                                  "%20leading", std::string(129, 'n')}) {
    BadRequest r = upload("scene named '" + name + "'", glb, "model/gltf-binary", "/v1/scenes?name=" + name);
    r.field = "name";
    cases.push_back(r);
  }
  BadRequest param = upload("unknown query parameter on an upload", glb, "model/gltf-binary", "/v1/scenes?format=glb");
  param.field = "format";
  cases.push_back(param);
}

void add_broken_multipart(std::vector<BadRequest>& cases) {
  std::string bin;
  const std::string gltf = testing::make_test_gltf("geometry.bin", &bin);
  const auto multipart = [&](std::string name, httplib::MultipartFormDataItems parts,
                             std::optional<std::string> field = std::nullopt) {
    BadRequest r;
    r.name = std::move(name);
    r.path = "/v1/scenes";
    r.parts = std::move(parts);
    r.field = std::move(field);
    cases.push_back(r);
  };
  for (const std::string& filename : std::vector<std::string>{"../evil.gltf", "a/../b.gltf", "..", "/etc/passwd", "c:\\x.gltf", ".gltf",
                                      "x\x01.gltf", "..\\..\\x.gltf", "C:/x.gltf", "a//b.gltf", "a/.b/c.gltf"}) {
    multipart("multipart file named '" + filename + "'",
              {{"scene", gltf, filename, ""}, {"buffer", bin, "geometry.bin", ""}}, "filename");
  }
  multipart("multipart buffer named '../geometry.bin'",
            {{"scene", gltf, "scene.gltf", ""}, {"buffer", bin, "../geometry.bin", ""}}, "filename");
  // A part without a filename is the file its part name names: the same path rule.
  multipart("multipart part without a filename, named ../scene.gltf",
            {{"../scene.gltf", gltf, "", ""}, {"buffer", bin, "geometry.bin", ""}}, "filename");
  multipart("multipart .gltf without its buffer", {{"scene", gltf, "scene.gltf", ""}});
  multipart("multipart buffer without a .gltf", {{"buffer", bin, "geometry.bin", ""}});
  multipart("multipart with two .gltf files",
            {{"a", gltf, "a.gltf", ""}, {"b", gltf, "b.gltf", ""}, {"buffer", bin, "geometry.bin", ""}});
  std::string escaping = gltf;
  escaping.replace(escaping.find("\"geometry.bin\""), 14, "\"../geometry.bin\"");
  multipart("multipart .gltf naming ../geometry.bin",
            {{"scene", escaping, "scene.gltf", ""}, {"buffer", bin, "geometry.bin", ""}});
  std::string absolute = gltf;
  absolute.replace(absolute.find("\"geometry.bin\""), 14, "\"file:///etc/passwd\"");
  multipart("multipart .gltf naming file:///etc/passwd",
            {{"scene", absolute, "scene.gltf", ""}, {"buffer", bin, "geometry.bin", ""}});
  multipart("multipart .gltf that is not JSON",
            {{"scene", gltf.substr(0, gltf.size() / 2), "scene.gltf", ""}, {"buffer", bin, "geometry.bin", ""}});
  multipart("multipart buffer cut short",
            {{"scene", gltf, "scene.gltf", ""}, {"buffer", bin.substr(0, bin.size() / 2), "geometry.bin", ""}});
  multipart("multipart with a .txt file", {{"notes", "hello", "notes.txt", ""}});

  BadRequest no_boundary = upload("multipart without a boundary", "--x\r\n\r\n", "multipart/form-data");
  cases.push_back(no_boundary);
  BadRequest garbage = upload("multipart body that is not multipart", "just text", "multipart/form-data; boundary=zz");
  cases.push_back(garbage);
}

BadRequest route(std::string method, std::string path, int status, std::string code,
                 std::optional<std::string> field = std::nullopt) {
  BadRequest r;
  r.name = method + " " + path;
  r.method = std::move(method);
  r.path = std::move(path);
  r.content_type = "";
  r.status = status;
  r.code = std::move(code);
  r.field = std::move(field);
  return r;
}

void add_bad_routes_and_ids(std::vector<BadRequest>& cases) {
  const std::vector<std::string> bad_job_ids = {"abc", std::string(31, 'a'), std::string(33, 'a'),
                                                std::string(32, 'A'), std::string(32, 'g'), "..", "%2e%2e",
                                                "cornell", kZeroJobId + "%00", "%20" + std::string(29, 'a')};
  const std::vector<std::pair<std::string, std::string>> job_routes = {
      {"GET", ""}, {"DELETE", ""}, {"GET", "/image.exr"}, {"GET", "/stats.json"}, {"GET", "/preview.png"},
      {"GET", "/events"}};
  for (const auto& [method, suffix] : job_routes) {
    for (const std::string& id : bad_job_ids) cases.push_back(route(method, "/v1/jobs/" + id + suffix, 404, "not_found"));
    cases.push_back(route(method, "/v1/jobs/" + kZeroJobId + suffix, 404, "not_found"));  // well formed, unknown
  }
  for (const std::string& method : std::vector<std::string>{"GET", "DELETE"}) {
    for (const std::string& id : std::vector<std::string>{std::string("XYZ"), std::string(63, 'a'), std::string(65, 'a'),
                                  std::string(64, 'A'), std::string(".."), std::string("Cornell"),
                                  std::string("a%20b"), std::string("%2e%2e%2fjobs"), kZeroSceneId}) {
      cases.push_back(route(method, "/v1/scenes/" + id, 404, "not_found"));
    }
  }
  for (const std::string& path : std::vector<std::string>{"/v1", "/v1/", "/v1/jobs/", "/v1/scenes/", "/v1/job", "/V1/jobs",
                                  "/v1/jobs/" + kZeroJobId + "/image.png", "/v1/jobs/" + kZeroJobId + "/events/x",
                                  "/healthz/", "/metrics.txt", "/v1/methods/ours", "//v1/jobs", "/index.html",
                                  "/v1/jobs/../scenes", "/v1/scenes/cornell/jobs"}) {
    cases.push_back(route("GET", path, 404, "not_found", ""));
  }
  const std::string job = "/v1/jobs/" + kZeroJobId;
  for (const auto& [method, path] : std::vector<std::pair<std::string, std::string>>{
           {"PUT", "/v1/jobs"}, {"PATCH", "/v1/jobs"}, {"DELETE", "/v1/jobs"}, {"PUT", "/v1/scenes"},
           {"DELETE", "/v1/scenes"}, {"POST", job}, {"PUT", job}, {"PATCH", "/v1/scenes/cornell"},
           {"POST", "/v1/scenes/cornell"}, {"POST", "/healthz"}, {"DELETE", "/healthz"}, {"POST", "/metrics"},
           {"PUT", "/metrics"}, {"POST", "/v1/methods"}, {"DELETE", "/v1/methods"}, {"POST", job + "/events"},
           {"DELETE", job + "/image.exr"}, {"OPTIONS", "/v1/jobs"}, {"PUT", job + "/stats.json"}}) {
    cases.push_back(route(method, path, 405, "method_not_allowed", ""));
  }
}

void add_bad_query_parameters(std::vector<BadRequest>& cases) {
  for (const std::string& query : std::vector<std::string>{"state=bogus", "state=", "state=Running", "state=unspecified", "state=7",
                                   "state=JOB_STATE_", "state=running%00"}) {
    cases.push_back(route("GET", "/v1/jobs?" + query, 400, "invalid_argument", "state"));
  }
  for (const std::string& query : std::vector<std::string>{"limit=-1", "limit=abc", "limit=1.5", "limit=99999999999", "limit=",
                                   "limit=1&limit=2", "limit=0x10", "limit=%201"}) {
    cases.push_back(route("GET", "/v1/jobs?" + query, 400, "invalid_argument", "limit"));
  }
  cases.push_back(route("GET", "/v1/jobs?foo=1", 400, "invalid_argument", "foo"));
  cases.push_back(route("GET", "/v1/jobs?STATE=running", 400, "invalid_argument", "STATE"));
  cases.push_back(route("GET", "/v1/scenes?x=1", 400, "invalid_argument", "x"));
  cases.push_back(route("GET", "/healthz?verbose=1", 400, "invalid_argument", "verbose"));
  cases.push_back(route("GET", "/v1/methods?method=ours", 400, "invalid_argument", "method"));
  cases.push_back(route("GET", "/metrics?format=json", 400, "invalid_argument", "format"));
  cases.push_back(route("GET", "/v1/scenes/cornell?full=1", 400, "invalid_argument", "full"));
  BadRequest body_on_get = route("GET", "/v1/jobs", 400, "invalid_argument");
  body_on_get.name = "GET /v1/jobs with a body";
  body_on_get.body = "x";
  body_on_get.content_type = "text/plain";
  cases.push_back(body_on_get);
  BadRequest body_on_delete = route("DELETE", "/v1/jobs/" + kZeroJobId, 400, "invalid_argument");
  body_on_delete.name = "DELETE /v1/jobs/{id} with a body";
  body_on_delete.body = "{}";
  body_on_delete.content_type = "application/json";
  cases.push_back(body_on_delete);
}

BadRequest raw(std::string name, std::string bytes, int status, std::string code) {
  BadRequest r;
  r.name = std::move(name);
  r.raw = std::move(bytes);
  r.status = status;
  r.code = std::move(code);
  return r;
}

std::string chunked(const std::string& body, size_t chunk_bytes) {
  std::string out;
  for (size_t at = 0; at < body.size(); at += chunk_bytes) {
    const std::string piece = body.substr(at, chunk_bytes);
    char size[32];
    std::snprintf(size, sizeof size, "%zx\r\n", piece.size());
    out += size + piece + "\r\n";
  }
  return out + "0\r\n\r\n";
}

/// The server runs with --max-upload-mb 1 and --request-timeout 1; JSON bodies are limited to 1 MiB.
void add_oversize_and_broken_http(std::vector<BadRequest>& cases) {
  const auto post_header = [](const std::string& path, const std::string& type, const std::string& length) {
    return "POST " + path + " HTTP/1.1\r\nHost: x\r\nContent-Type: " + type + "\r\nContent-Length: " + length +
           "\r\n\r\n";
  };
  cases.push_back(raw("JSON body announced over 1 MiB", post_header("/v1/jobs", "application/json", "1048577"), 413,
                      "payload_too_large"));
  cases.push_back(raw("JSON body announced at 90 TB", post_header("/v1/jobs", "application/json", "99999999999999"),
                      413, "payload_too_large"));
  const std::string big_json = "{\"sceneId\":\"cornell\"" + std::string(1 << 20, ' ') + "}";
  cases.push_back(raw("JSON body over 1 MiB, sent", post_header("/v1/jobs", "application/json",
                                                                std::to_string(big_json.size())) + big_json,
                      413, "payload_too_large"));
  cases.push_back(raw("chunked JSON body over 1 MiB",
                      "POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                      "Transfer-Encoding: chunked\r\n\r\n" + chunked(big_json, 64 << 10),
                      413, "payload_too_large"));
  cases.push_back(raw("upload announced over 1 MiB", post_header("/v1/scenes", "model/gltf-binary", "1048577"), 413,
                      "payload_too_large"));
  cases.push_back(raw("upload announced at 2^64 - 1 bytes",
                      post_header("/v1/scenes", "model/gltf-binary", "18446744073709551615"), 413, "payload_too_large"));
  const std::string big_glb = testing::make_test_glb() + std::string((1 << 20) + 1, '\0');
  cases.push_back(raw("chunked upload over 1 MiB",
                      "POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: model/gltf-binary\r\n"
                      "Transfer-Encoding: chunked\r\n\r\n" + chunked(big_glb, 128 << 10),
                      413, "payload_too_large"));
  cases.push_back(raw("multipart upload over 1 MiB, chunked",
                      "POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: multipart/form-data; boundary=B\r\n"
                      "Transfer-Encoding: chunked\r\n\r\n" +
                          chunked("--B\r\nContent-Disposition: form-data; name=\"f\"; filename=\"big.glb\"\r\n\r\n" +
                                      big_glb + "\r\n--B--\r\n",
                                  128 << 10),
                      413, "payload_too_large"));
  cases.push_back(raw("Expect: 100-continue for an upload over the limit",
                      "POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: model/gltf-binary\r\n"
                      "Content-Length: 5000000\r\nExpect: 100-continue\r\n\r\n",
                      413, "payload_too_large"));
  cases.push_back(raw("Content-Length not a number", post_header("/v1/jobs", "application/json", "abc"), 400,
                      "invalid_argument"));
  cases.push_back(raw("Content-Length negative", post_header("/v1/jobs", "application/json", "-1"), 400,
                      "invalid_argument"));
  cases.push_back(raw("Content-Length over 2^64", post_header("/v1/scenes", "model/gltf-binary",
                                                              "18446744073709551616"),
                      400, "invalid_argument"));
  cases.push_back(raw("body shorter than its Content-Length",
                      post_header("/v1/jobs", "application/json", "100") + "{\"sceneId\":", 400, "invalid_argument"));
  cases.push_back(raw("request target of 9000 bytes", "GET /v1/jobs?limit=" + std::string(9000, '1') +
                                                          " HTTP/1.1\r\nHost: x\r\n\r\n",
                      414, "invalid_argument"));
  // A well-formed method the server does not implement, on a path it has: 405 with Allow (issue 10's fuzzer sent
  // QUERY); on a path it does not have, the request line stays malformed to httplib.
  cases.push_back(raw("unknown HTTP method", "FOO /v1/jobs HTTP/1.1\r\nHost: x\r\n\r\n", 405, "method_not_allowed"));
  cases.push_back(raw("QUERY method", "QUERY /v1/jobs/" + kZeroJobId + " HTTP/1.1\r\nHost: x\r\n\r\n", 405,
                      "method_not_allowed"));
  cases.push_back(raw("lower-case HTTP method", "get /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 405, "method_not_allowed"));
  cases.push_back(raw("unknown HTTP method on an unknown path", "FOO /nowhere HTTP/1.1\r\nHost: x\r\n\r\n", 400,
                      "invalid_argument"));
  cases.push_back(raw("HTTP method with a bad character", "GE\"T /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 400,
                      "invalid_argument"));
  cases.push_back(raw("request line of garbage", "GARBAGE\r\n\r\n", 400, "invalid_argument"));
  cases.push_back(raw("request line without a version", "GET /healthz\r\n\r\n", 400, "invalid_argument"));
  cases.push_back(raw("target that is not a path", "GET healthz HTTP/1.1\r\nHost: x\r\n\r\n", 404, "not_found"));
}

class HttpMalformedRequests : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(folder_.path() + "/data", std::vector<std::string>{"--max-upload-mb", "1", "--request-timeout", "1"});
  }
  void TearDown() override {
    if (!HasFailure()) return;
    const std::string output = server_->output();
    std::cerr << "server output (its end):\n" << output.substr(output.size() > 6000 ? output.size() - 6000 : 0);
  }

  HttpReply send(const BadRequest& r) {
    HttpTestClient http(server_->http_port());
    if (!r.raw.empty()) return raw_request(server_->http_port(), r.raw);
    if (!r.parts.empty()) return http.post_multipart(r.path, r.parts, r.headers);
    return http.send(r.method, r.path, r.body, r.content_type, r.headers);
  }

  TemporaryFolder folder_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(HttpMalformedRequests, EachIsRefusedWithTheErrorBodyAndTheServerStaysHealthy) {
  HttpTestClient http(server_->http_port());
  // What the server accepted before the onslaught, which must still be there after it.
  const HttpReply scene = http.post("/v1/scenes?name=kept.glb", testing::make_test_glb(), "model/gltf-binary");
  ASSERT_EQ(scene.status, 201) << scene;
  const Json accepted_job = submit_job(http, tiny_job(scene.json()["id"]));
  ASSERT_TRUE(accepted_job.is_object());
  ASSERT_EQ(wait_until_final(http, accepted_job["id"])["state"], "JOB_STATE_SUCCEEDED");

  std::vector<BadRequest> cases;
  add_broken_json(cases);
  add_wrong_types(cases);
  add_out_of_range(cases);
  add_unknown_fields(cases);
  add_job_headers_and_types(cases);
  add_broken_scenes(cases);
  add_broken_multipart(cases);
  add_bad_routes_and_ids(cases);
  add_bad_query_parameters(cases);
  add_oversize_and_broken_http(cases);
  ASSERT_GE(cases.size(), 200u);
  std::cout << "[          ] " << cases.size() << " malformed requests\n";

  std::set<std::string> names;
  for (const BadRequest& r : cases) {
    EXPECT_TRUE(names.insert(r.name).second) << "two cases named " << r.name;
    const HttpReply reply = send(r);
    EXPECT_TRUE(is_error(reply, r.status, r.code, r.field)) << "case: " << r.name;
    if (r.status == 405) {
      EXPECT_FALSE(reply.header("Allow").empty()) << "case: " << r.name;
    }
    ASSERT_TRUE(server_->running()) << "the server died on: " << r.name;
  }

  EXPECT_EQ(http.get("/healthz").status, 200);
  const Json scenes = http.get("/v1/scenes").json()["scenes"];
  std::set<std::string> scene_ids;
  for (const Json& s : scenes) scene_ids.insert(s["id"]);
  EXPECT_EQ(scene_ids, (std::set<std::string>{"cornell", scene.json()["id"]}));  // nothing malformed was stored
  const Json jobs = http.get("/v1/jobs").json()["jobs"];
  ASSERT_EQ(jobs.size(), 1u) << jobs.dump();  // no malformed submission became a job
  EXPECT_EQ(jobs[0]["id"], accepted_job["id"]);
  EXPECT_EQ(jobs[0]["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(http.get("/v1/jobs/" + accepted_job["id"].get<std::string>() + "/image.exr").status, 200);
}

}  // namespace
}  // namespace dacrt::server::http_testing
