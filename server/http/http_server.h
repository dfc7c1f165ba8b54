#pragma once
// The HTTP API of the render service (cpp-httplib): the routes of http_routes.h over a Backend, bearer-token
// auth, body limits, request timeouts, the error body on every failure, and one log line per request.

#include <chrono>
#include <memory>
#include <string>

#include "server/core/backend.h"

namespace dacrt::server {

struct HttpServerOptions {
  std::string token;  ///< non-empty: every route but GET /healthz needs "Authorization: Bearer <token>"
  /// Threads serving connections. An event stream holds one for its life, so there are many; at most
  /// threads - 16 streams are open at once (beyond: 429).
  int threads = 64;
  std::chrono::milliseconds event_keepalive_interval{15'000};
  bool access_log = true;  ///< one line per request on stderr
};

class HttpServer {
 public:
  /// `backend` must outlive the server. Request timeouts and body limits come from backend.config().limits.
  HttpServer(Backend& backend, HttpServerOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds the listening socket; port 0 picks a free one. Returns the port bound. Throws std::runtime_error
  /// naming the address when it cannot be bound.
  int bind(const std::string& host, int port);
  /// Serves until stop() (call bind() first). Blocks; run it on a thread of its own.
  void run();
  /// Stops accepting, ends open event streams, and makes run() return once the requests in progress are answered.
  /// Safe to call from any thread, more than once.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dacrt::server
