// The browser viewer served by dacrt-server (server/http/viewer_assets.h): index.html at /, its script and style
// sheet under /viewer/, all compiled into the binary, with no token needed for them (the API still needs it),
// and nothing they load from elsewhere. The viewer itself is tested in Chromium by client/python/tests/viewer.
#include <gtest/gtest.h>

#include <regex>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpViewer, IndexScriptAndStylesAreServedWithoutATokenAndTheApiStillNeedsOne) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data", {"--token", "viewer-token"});
  HttpTestClient anonymous(server.http_port());

  const HttpReply index = anonymous.get("/");
  ASSERT_EQ(index.status, 200) << index;
  EXPECT_EQ(index.header("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index.body.find("<title>dacrt viewer</title>"), std::string::npos) << index.body;
  EXPECT_TRUE(index.header("Content-Security-Policy").starts_with("default-src 'self'"));
  EXPECT_EQ(index.header("X-Content-Type-Options"), "nosniff");
  // Everything the page loads is on this server: no http(s):// URL in a src or href.
  EXPECT_FALSE(std::regex_search(index.body, std::regex(R"((src|href)=\"(https?:)?//)"))) << index.body;

  // The page names its two files, and both are served (when Node.js built them; else the page says so).
  if (index.body.find("/viewer/app.js") != std::string::npos) {
    const HttpReply script = anonymous.get("/viewer/app.js");
    ASSERT_EQ(script.status, 200) << script.status;
    EXPECT_EQ(script.header("Content-Type"), "text/javascript; charset=utf-8");
    EXPECT_GT(script.body.size(), 10000u);  // the bundle, Observable Plot included
    EXPECT_EQ(script.body.find("cdn."), std::string::npos);
    const HttpReply styles = anonymous.get("/viewer/app.css");
    ASSERT_EQ(styles.status, 200) << styles.status;
    EXPECT_EQ(styles.header("Content-Type"), "text/css; charset=utf-8");
    EXPECT_EQ(anonymous.send("HEAD", "/viewer/app.js").status, 200);
  } else {
    EXPECT_NE(index.body.find("not built"), std::string::npos) << index.body;
  }

  EXPECT_TRUE(is_error(anonymous.get("/v1/jobs"), 401, "unauthenticated", ""));
  HttpTestClient authorised(server.http_port());
  EXPECT_EQ(authorised.get("/v1/jobs", {{"Authorization", "Bearer viewer-token"}}).status, 200);
}

TEST(HttpViewer, OtherMethodsOnTheViewerAre405) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  for (const char* method : {"POST", "PUT", "DELETE"}) {
    const HttpReply reply = http.send(method, "/");
    EXPECT_TRUE(is_error(reply, 405, "method_not_allowed", "")) << method;
    EXPECT_EQ(reply.header("Allow"), "GET") << method;
  }
}

}  // namespace
}  // namespace dacrt::server::http_testing
