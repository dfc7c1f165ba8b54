#pragma once
// What the HTTP tests share: a cpp-httplib client of a real dacrt-server (as a user's script would have), a raw
// socket for requests no well-behaved client sends, the check that an answer is the service's error body, and
// helpers to submit a job and wait for it. Header-only: tests/server/CMakeLists.txt builds every *_test.cpp and
// lists its support files by name.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace dacrt::server::http_testing {

using Json = nlohmann::json;

struct HttpReply {
  int status = 0;         ///< 0: no answer; `error` says why
  std::string body;
  httplib::Headers headers;
  std::string error;

  std::string header(const std::string& name) const {
    const auto found = headers.find(name);
    return found == headers.end() ? std::string() : found->second;
  }
  /// The body as JSON; a null value when it is not JSON (the assertion that follows then fails readably).
  Json json() const { return Json::parse(body, nullptr, false); }
};

inline std::ostream& operator<<(std::ostream& out, const HttpReply& reply) {
  return out << "HTTP " << reply.status << (reply.error.empty() ? "" : " (" + reply.error + ")") << ": "
             << reply.body.substr(0, 400);
}

class HttpTestClient {
 public:
  explicit HttpTestClient(int port, std::string token = {}) : client_("127.0.0.1", port), token_(std::move(token)) {
    client_.set_connection_timeout(5);
    client_.set_read_timeout(60);
    client_.set_write_timeout(60);
  }

  HttpReply get(const std::string& path, httplib::Headers headers = {}) {
    return reply(client_.Get(path, with_token(std::move(headers))));
  }
  HttpReply del(const std::string& path, httplib::Headers headers = {}) {
    return reply(client_.Delete(path, with_token(std::move(headers))));
  }
  /// POST /v1/jobs/{id}:cancel.
  HttpReply cancel(const std::string& job_id) { return send("POST", "/v1/jobs/" + job_id + ":cancel"); }
  HttpReply post(const std::string& path, const std::string& body, const std::string& content_type,
                 httplib::Headers headers = {}) {
    return reply(client_.Post(path, with_token(std::move(headers)), body, content_type));
  }
  HttpReply post_json(const std::string& path, const Json& body, httplib::Headers headers = {}) {
    return post(path, body.dump(), "application/json", std::move(headers));
  }
  HttpReply post_multipart(const std::string& path, const httplib::MultipartFormDataItems& items,
                           httplib::Headers headers = {}) {
    return reply(client_.Post(path, with_token(std::move(headers)), items));
  }
  /// Any method, body optional ("" sends none).
  HttpReply send(const std::string& method, const std::string& path, const std::string& body = {},
                 const std::string& content_type = {}, httplib::Headers headers = {}) {
    httplib::Request request;
    request.method = method;
    request.path = path;
    request.headers = with_token(std::move(headers));
    if (!body.empty() || !content_type.empty()) {
      request.body = body;
      if (!content_type.empty()) request.set_header("Content-Type", content_type);
    }
    return reply(client_.send(request));
  }
  /// GET whose body arrives piece by piece (event streams): `receive` returns false to stop reading.
  HttpReply get_streaming(const std::string& path, const std::function<bool(const char*, size_t)>& receive) {
    return reply(client_.Get(path, with_token({}), receive));
  }

 private:
  httplib::Headers with_token(httplib::Headers headers) const {
    if (!token_.empty() && !headers.count("Authorization")) headers.emplace("Authorization", "Bearer " + token_);
    return headers;
  }
  static HttpReply reply(const httplib::Result& result) {
    HttpReply out;
    if (!result) {
      out.error = httplib::to_string(result.error());
      return out;
    }
    out.status = result->status;
    out.body = result->body;
    out.headers = result->headers;
    return out;
  }

  httplib::Client client_;
  std::string token_;
};

/// A connection to the server on loopback with 10 s send and receive timeouts, `bytes` sent on it (as far as the
/// server reads them: it may answer and stop reading before the end). -1 when it cannot connect.
inline int connect_and_send(int port, const std::string& bytes) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += size_t(n);
  }
  return fd;
}

/// Sends `bytes` on a fresh connection and returns everything the server writes until it closes the connection,
/// and whether it did (false: the 10 s receive timeout passed first).
inline std::pair<std::string, bool> raw_exchange_until_closed(int port, const std::string& bytes) {
  const int fd = connect_and_send(port, bytes);
  if (fd < 0) return {"", false};
  std::string text;
  char buffer[4096];
  bool closed = false;
  while (true) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      closed = n == 0;
      break;
    }
    text.append(buffer, size_t(n));
  }
  close(fd);
  return {text, closed};
}

/// Sends `bytes` on a fresh connection and returns the first response the server writes (status, headers, and a
/// body of its Content-Length). For requests a client library would refuse to send: broken request lines, lying
/// Content-Lengths, unknown HTTP methods. The sending side stays open (httplib takes a half-closed connection for
/// a client that has gone and answers nothing).
inline HttpReply raw_request(int port, const std::string& bytes) {
  HttpReply out;
  const int fd = connect_and_send(port, bytes);
  if (fd < 0) {
    out.error = "connect failed";
    return out;
  }
  std::string text;
  char buffer[4096];
  while (true) {
    const size_t header_end = text.find("\r\n\r\n");
    if (header_end != std::string::npos) {
      // Enough once the body of the announced length is in. Without a Content-Length the body would run to the
      // connection's end, so the reader waits for that (and the missing header fails is_error below).
      const size_t at = text.find("Content-Length: ");
      if (at != std::string::npos && at < header_end &&
          text.size() >= header_end + 4 + std::stoul(text.substr(at + 16))) {
        break;
      }
    }
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    text.append(buffer, size_t(n));
  }
  close(fd);
  const size_t header_end = text.find("\r\n\r\n");
  if (!text.starts_with("HTTP/1.1 ") || header_end == std::string::npos) {
    out.error = "no HTTP response: '" + text.substr(0, 200) + "'";
    return out;
  }
  out.status = std::stoi(text.substr(9, 3));
  size_t line_start = text.find("\r\n") + 2;
  while (line_start < header_end) {
    const size_t line_end = text.find("\r\n", line_start);
    const std::string line = text.substr(line_start, line_end - line_start);
    const size_t colon = line.find(": ");
    if (colon != std::string::npos) out.headers.emplace(line.substr(0, colon), line.substr(colon + 2));
    line_start = line_end + 2;
  }
  const std::string length = out.header("Content-Length");
  out.body = text.substr(header_end + 4, length.empty() ? std::string::npos : std::stoul(length));
  return out;
}

/// Whether `reply` is the service's error answer: the status, Content-Type application/json and
/// {"error":{"code","message","field"}} with that code, a non-empty message and, when `field` is given, that
/// field ("" for none).
inline ::testing::AssertionResult is_error(const HttpReply& reply, int status, const std::string& code,
                                           const std::optional<std::string>& field = std::nullopt) {
  if (reply.status != status) {
    return ::testing::AssertionFailure() << "expected status " << status << ", got " << reply;
  }
  if (!reply.header("Content-Type").starts_with("application/json")) {
    return ::testing::AssertionFailure() << "Content-Type is '" << reply.header("Content-Type") << "': " << reply;
  }
  // Delimited, so that a client on a kept-alive connection knows where the answer ends (a compressed body's
  // length is that of the compressed bytes).
  if (reply.header("Content-Encoding").empty() && reply.header("Content-Length") != std::to_string(reply.body.size())) {
    return ::testing::AssertionFailure() << "Content-Length '" << reply.header("Content-Length") << "' for "
                                         << reply.body.size() << " bytes: " << reply;
  }
  const Json body = reply.json();
  if (!body.is_object() || body.size() != 1 || !body.contains("error") || !body["error"].is_object()) {
    return ::testing::AssertionFailure() << "not an error body: " << reply;
  }
  const Json& error = body["error"];
  for (const char* key : {"code", "message", "field"}) {
    if (!error.contains(key) || !error[key].is_string()) {
      return ::testing::AssertionFailure() << "error." << key << " missing or not a string: " << reply;
    }
  }
  if (error["code"] != code) return ::testing::AssertionFailure() << "expected code " << code << ": " << reply;
  if (error["message"].get<std::string>().empty()) return ::testing::AssertionFailure() << "empty message: " << reply;
  if (field && error["field"] != *field) {
    return ::testing::AssertionFailure() << "expected field '" << *field << "': " << reply;
  }
  return ::testing::AssertionSuccess();
}

/// A render that takes milliseconds: the built-in Cornell box at 32x32, 1 spp, 2 bounces.
inline Json tiny_job(const std::string& scene_id = "cornell") {
  return {{"sceneId", scene_id}, {"width", 32}, {"height", 32}, {"spp", 1}, {"bounces", 2}};
}

inline bool is_final_state(const std::string& state) {
  return state == "JOB_STATE_SUCCEEDED" || state == "JOB_STATE_FAILED" || state == "JOB_STATE_CANCELLED";
}

/// POST /v1/jobs, expecting 202; returns the job (null JSON after a failed expectation).
inline Json submit_job(HttpTestClient& client, const Json& spec, httplib::Headers headers = {}) {
  const HttpReply reply = client.post_json("/v1/jobs", spec, std::move(headers));
  EXPECT_EQ(reply.status, 202) << reply;
  return reply.status == 202 ? reply.json() : Json();
}

/// A render that never ends by itself within a test, on any machine: 2^28 paths (the most a job may have) of up
/// to 32 bounces, minutes even on many fast cores. Tests that need a job still running (or one still queued
/// behind it) when they act use it, and cancel it or stop the server.
inline Json long_job() {
  return {{"sceneId", "cornell"}, {"width", 128}, {"height", 128}, {"spp", 16384}, {"bounces", 32}};
}

/// Polls GET /v1/jobs/{id} until `done(job)` holds (or `guard` passes: a guard against a hang, not a measure; it
/// fails the test); returns the last job seen.
template <typename Done>
Json wait_until(HttpTestClient& client, const std::string& id, Done&& done,
                std::chrono::seconds guard = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + guard;
  Json job;
  while (std::chrono::steady_clock::now() < deadline) {
    const HttpReply reply = client.get("/v1/jobs/" + id);
    if (reply.status != 200) {
      ADD_FAILURE() << "GET /v1/jobs/" << id << ": " << reply;
      return job;
    }
    job = reply.json();
    if (done(job)) return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "job " << id << " did not get there within " << guard.count() << " s: " << job.dump();
  return job;
}

/// Polls GET /v1/jobs/{id} until a final state; returns the last job seen.
inline Json wait_until_final(HttpTestClient& client, const std::string& id,
                             std::chrono::seconds guard = std::chrono::seconds(120)) {
  return wait_until(client, id, [](const Json& job) { return is_final_state(job.value("state", "")); }, guard);
}

/// Polls until the job has left the queue (a worker started it); returns it then.
inline Json wait_until_started(HttpTestClient& client, const std::string& id) {
  return wait_until(client, id, [](const Json& job) { return job.value("state", "") != "JOB_STATE_QUEUED"; });
}

/// Writes bytes to a file (for reading a downloaded image with dacrt::read_image).
inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace dacrt::server::http_testing
