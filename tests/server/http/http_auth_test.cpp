// dacrt-server --token: every route but GET /healthz needs "Authorization: Bearer <token>"; a missing or wrong
// token is 401 with the error body and WWW-Authenticate, and does nothing.
#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

const std::string kToken = "s3cret-token_42";

TEST(HttpAuth, TokenIsNeededOnEveryRouteButHealthz) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data", {"--token", kToken});
  HttpTestClient anonymous(server.http_port());
  const std::string job = "/v1/jobs/" + std::string(32, '0');
  std::vector<std::pair<std::string, std::string>> routes = {
      {"GET", "/v1/scenes"}, {"GET", "/v1/scenes/cornell"}, {"DELETE", "/v1/scenes/cornell"},
      {"GET", "/v1/jobs"},   {"GET", job},                  {"DELETE", job},
      {"GET", job + "/image.exr"}, {"GET", job + "/stats.json"}, {"GET", job + "/preview.png"},
      {"GET", job + "/events"}, {"GET", "/v1/methods"}, {"GET", "/metrics"}, {"GET", "/no/such/route"},
      {"PUT", "/v1/jobs"}, {"POST", job + ":cancel"}, {"POST", job + ":requeue"}, {"TRACE", "/v1/jobs"}};
  for (const auto& [method, path] : routes) {
    const HttpReply reply = anonymous.send(method, path);
    EXPECT_TRUE(is_error(reply, 401, "unauthenticated", "")) << method << " " << path;
    EXPECT_TRUE(reply.header("WWW-Authenticate").starts_with("Bearer")) << method << " " << path;
  }
  EXPECT_TRUE(is_error(anonymous.post_json("/v1/jobs", tiny_job()), 401, "unauthenticated"));
  EXPECT_TRUE(is_error(anonymous.post("/v1/scenes", testing::make_test_glb(), "model/gltf-binary"), 401,
                       "unauthenticated"));

  for (const std::string& header : std::vector<std::string>{"Bearer wrong", "Bearer " + kToken + "x", "Bearer " + kToken.substr(1),
                                    "Basic " + kToken, kToken, "Bearer", "Bearer  " + kToken, "Token " + kToken}) {
    EXPECT_TRUE(is_error(anonymous.get("/v1/scenes", {{"Authorization", header}}), 401, "unauthenticated"))
        << header;
    EXPECT_TRUE(is_error(anonymous.post_json("/v1/jobs", tiny_job(), {{"Authorization", header}}), 401,
                         "unauthenticated"))
        << header;
  }

  const HttpReply health = anonymous.get("/healthz");
  EXPECT_EQ(health.status, 200) << health;
  // /healthz needs no token for any method: a method it does not take is 405 with Allow, not 401 (issue 10's
  // fuzzer). QUERY is unknown to httplib, TRACE known; both are answered alike, with or without a token.
  for (const std::string method : {"TRACE", "QUERY", "POST"}) {
    for (const std::string& authorization : {std::string(), "Authorization: Bearer " + kToken + "\r\n"}) {
      const std::string request =
          method + " /healthz HTTP/1.1\r\nHost: x\r\n" + authorization + "Content-Length: 0\r\n\r\n";
      const HttpReply reply = raw_request(server.http_port(), request);
      EXPECT_TRUE(is_error(reply, 405, "method_not_allowed", "")) << method << " " << authorization << reply;
      EXPECT_EQ(reply.header("Allow"), "GET") << method;
    }
  }

  HttpTestClient authorized(server.http_port(), kToken);
  EXPECT_EQ(authorized.get("/v1/scenes").status, 200);
  EXPECT_EQ(anonymous.get("/v1/methods", {{"Authorization", "bearer " + kToken}}).status, 200);  // scheme: any case
  // Nothing the refused requests asked for happened: no job, no scene.
  EXPECT_TRUE(authorized.get("/v1/jobs").json()["jobs"].empty());
  EXPECT_EQ(authorized.get("/v1/scenes").json()["scenes"].size(), 1u);
  const Json submitted = submit_job(authorized, tiny_job());
  ASSERT_TRUE(submitted.is_object());
  EXPECT_EQ(wait_until_final(authorized, submitted["id"])["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(authorized.get("/v1/jobs/" + submitted["id"].get<std::string>() + "/image.exr").status, 200);
}

}  // namespace
}  // namespace dacrt::server::http_testing
