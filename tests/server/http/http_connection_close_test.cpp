// An answer sent before the request's body (or headers) was read ends the connection: what the client sent after
// the part the server read is body, not a request, and must be neither answered, logged nor counted. Every body
// below hides a well-formed request, so a server that read on would answer it (request smuggling). Pipelined
// requests on a kept-alive connection are still all answered.
#include <regex>

#include <gtest/gtest.h>

#include "tests/server/http/shared_server_test.h"

namespace dacrt::server::http_testing {
namespace {

const std::string kHiddenRequest = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";

size_t count_of(const std::string& text, const std::string& what) {
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

/// A request with `head` as its request line and a body that holds kHiddenRequest many times.
std::string with_hiding_body(const std::string& head, const std::string& content_type) {
  std::string body;
  while (body.size() < 64 * 1024) body += kHiddenRequest;
  return head + "\r\nHost: x\r\nContent-Type: " + content_type + "\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\n\r\n" + body;
}

/// HTTP requests answered so far, all codes, from /metrics (which counts itself only after answering).
uint64_t http_requests_counted(HttpTestClient& http) {
  const HttpReply reply = http.get("/metrics");
  const std::regex line(R"(dacrt_requests_total\{transport="http",code="[0-9]+"\} ([0-9]+))");
  uint64_t total = 0;
  for (std::sregex_iterator it(reply.body.begin(), reply.body.end(), line), end; it != end; ++it) {
    total += std::stoull((*it)[1].str());
  }
  return total;
}

class HttpConnectionClose : public SharedServerTest<HttpConnectionClose> {
 public:
  static std::vector<std::string> server_arguments() { return {"--max-upload-mb", "1"}; }
};

TEST_F(HttpConnectionClose, AnAnswerBeforeTheBodyWasReadIsTheLastOnItsConnection) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"refused by the upload handler before reading (unknown query parameter)",
       with_hiding_body("POST /v1/scenes?bogus=1 HTTP/1.1", "multipart/form-data; boundary=b")},
      {"refused before routing (no such route)", with_hiding_body("POST /v1/nothing HTTP/1.1", "application/json")},
      {"refused before routing (a body on a route that takes none)",
       with_hiding_body("POST /v1/methods HTTP/1.1", "application/json")},
      {"a method httplib does not know (its headers were not read)",
       with_hiding_body("QUERY /healthz HTTP/1.1", "application/json")},
      {"a malformed request line", "NOT A REQUEST LINE\r\n" + kHiddenRequest + kHiddenRequest},
      {"a body over the upload limit (refused by its Content-Length)",
       "POST /v1/scenes HTTP/1.1\r\nHost: x\r\nContent-Type: model/gltf-binary\r\nContent-Length: 5000000\r\n\r\n" +
           kHiddenRequest},
  };
  HttpTestClient http = client();
  const uint64_t before = http_requests_counted(http);
  for (const auto& [name, bytes] : cases) {
    SCOPED_TRACE(name);
    const auto [reply, closed] = raw_exchange_until_closed(server_->http_port(), bytes);
    EXPECT_TRUE(closed) << "the server kept the connection open";
    EXPECT_EQ(count_of(reply, "HTTP/1.1 "), 1u) << reply.substr(0, 600);
    EXPECT_EQ(count_of(reply, "\"status\":\"ok\""), 0u) << "the hidden request was answered";
    EXPECT_NE(reply.find("Connection: close"), std::string::npos) << reply.substr(0, 600);
    EXPECT_TRUE(reply.starts_with("HTTP/1.1 4")) << reply.substr(0, 200);
  }
  // One count for each case, one for the first /metrics call: nothing for the hidden requests.
  EXPECT_EQ(http_requests_counted(http), before + cases.size() + 1);
  const std::string log = server_->output();
  EXPECT_EQ(log.find("http - "), std::string::npos) << "a request without a client address was logged:\n" << log;
}

TEST_F(HttpConnectionClose, PipelinedRequestsAreAllAnswered) {
  const std::string last = "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
  const auto [reply, closed] = raw_exchange_until_closed(server_->http_port(), kHiddenRequest + kHiddenRequest + last);
  EXPECT_TRUE(closed) << "Connection: close on the last request should end the connection";
  EXPECT_EQ(count_of(reply, "HTTP/1.1 200"), 3u) << reply;
}

}  // namespace
}  // namespace dacrt::server::http_testing
