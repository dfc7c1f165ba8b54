// The route table's matching: a path with the wrong method is 405 with the methods it takes, an unknown path 404,
// and ids match one path segment only.
#include <gtest/gtest.h>

#include "server/http/http_routes.h"

namespace dacrt::server {
namespace {

TEST(HttpRoutes, MatchesMethodAndPath) {
  const RouteMatch job = match_route("GET", "/v1/jobs/abc");
  ASSERT_NE(job.route, nullptr);
  EXPECT_EQ(job.route->id, RouteId::get_job);
  EXPECT_EQ(match_route("DELETE", "/v1/jobs/abc").route->id, RouteId::delete_job);
  EXPECT_EQ(match_route("POST", "/v1/jobs/abc:cancel").route->id, RouteId::cancel_job);
  EXPECT_EQ(match_route("POST", "/v1/jobs/abc:requeue").route->id, RouteId::requeue_job);
  EXPECT_EQ(match_route("POST", "/v1/jobs/abc:cancel").route->body, RouteBody::none);
  EXPECT_EQ(match_route("GET", "/v1/jobs/abc/image.exr").route->id, RouteId::job_image);
  EXPECT_EQ(match_route("HEAD", "/healthz").route->id, RouteId::health);  // HEAD is answered as GET
  EXPECT_EQ(match_route("POST", "/v1/scenes").route->body, RouteBody::upload);
  EXPECT_EQ(match_route("POST", "/v1/jobs").route->body, RouteBody::json);
  EXPECT_FALSE(match_route("GET", "/healthz").route->needs_auth);
  EXPECT_TRUE(match_route("GET", "/metrics").route->needs_auth);
}

TEST(HttpRoutes, KnownPathWithAnotherMethodListsTheAllowedOnes) {
  const RouteMatch put = match_route("PUT", "/v1/jobs");
  EXPECT_EQ(put.route, nullptr);
  EXPECT_EQ(put.allowed, (std::vector<std::string>{"POST", "GET"}));
  EXPECT_EQ(match_route("POST", "/v1/jobs/x/events").allowed, std::vector<std::string>{"GET"});
  // A custom method is a path of its own: GET of it is 405, not the job "x:cancel".
  EXPECT_EQ(match_route("GET", "/v1/jobs/x:cancel").allowed, std::vector<std::string>{"POST"});
  EXPECT_EQ(match_route("DELETE", "/v1/jobs/x:requeue").allowed, std::vector<std::string>{"POST"});
}

TEST(HttpRoutes, OnlyAPathWhoseEveryRouteIsOpenNeedsNoToken) {
  EXPECT_FALSE(match_route("GET", "/healthz").needs_auth);
  EXPECT_FALSE(match_route("TRACE", "/healthz").needs_auth);  // 405 without a token, not 401
  EXPECT_TRUE(match_route("TRACE", "/v1/jobs").needs_auth);
  EXPECT_TRUE(match_route("GET", "/no/such/path").needs_auth);
  EXPECT_TRUE(match_route("GET", "/metrics").needs_auth);
}

TEST(HttpRoutes, MethodTokensAreRfc9110Tokens) {
  for (const char* method : {"GET", "QUERY", "FOO", "get", "M-SEARCH", "X_1"}) EXPECT_TRUE(is_method_token(method));
  for (const char* method : {"", "GE T", "GET/", "G\"T", "G:T", "G\x01"}) EXPECT_FALSE(is_method_token(method));
}

TEST(HttpRoutes, UnknownPathsMatchNothing) {
  for (const char* path : {"/", "/v1", "/v1/jobs/", "/v1/jobs/a/b", "/v1/jobs/a/imageXexr", "/v1/jobs//events",
                           "/healthz/", "/v1/scenes/a/b", "/v1/jobs/a:b", "/v1/jobs/a:cancel/x", "/v1/jobs/:cancel"}) {
    const RouteMatch match = match_route("GET", path);
    EXPECT_EQ(match.route, nullptr) << path;
    EXPECT_TRUE(match.allowed.empty()) << path;
  }
}

TEST(HttpRoutes, PathRegexEscapesDotsAndCapturesOneSegment) {
  const HttpRoute route{RouteId::job_image, "GET", "/v1/jobs/{id}/image.exr"};
  EXPECT_EQ(route.path_regex(), "/v1/jobs/([^/:]+)/image\\.exr");
}

}  // namespace
}  // namespace dacrt::server
