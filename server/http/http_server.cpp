// HttpServer: cpp-httplib set up for the service. Before a route's handler runs (and before any body byte is
// read), the pre-routing step checks the token, tells 404 from 405 and compares Content-Length with the route's
// limit; handlers throw ApiError, caught here once per request; httplib's own refusals (a malformed request line,
// a body over the payload limit) get the same error body from the error handler.
#include "server/http/http_server.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include <httplib.h>

#include "server/http/access_log.h"
#include "server/core/bearer_token.h"
#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/http_listener.h"
#include "server/http/http_routes.h"
#include "server/http/viewer_assets.h"

namespace dacrt::server {
namespace {

using Clock = std::chrono::steady_clock;
using httplib::Request;
using httplib::Response;
using HandlerResponse = httplib::Server::HandlerResponse;

// httplib answers a request on one pool thread from its first byte to its log line, so the start time can wait
// in a thread_local between the pre-routing step and the logger.
thread_local Clock::time_point request_start;
thread_local bool request_started = false;

bool declares_body(const Request& request) {
  const std::string length = request.get_header_value("Content-Length");
  return (!length.empty() && length != "0") || request.has_header("Transfer-Encoding");
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

/// Runs a handler and turns what it throws into the error body: the one catch point of the HTTP transport.
void run_guarded(Response& response, const std::function<void()>& handler) {
  try {
    handler();
  } catch (const ApiError& error) {
    set_error_response(response, error);
  } catch (const std::bad_alloc&) {
    set_error_response(response, ApiError(ErrorCode::internal, "out of memory"));
  } catch (const std::exception& error) {
    set_error_response(response, ApiError(ErrorCode::internal, error.what()));
  }
}

/// A request line with a well-formed method that httplib does not know (QUERY, FOO, get): httplib refuses it
/// with 400 before any route or header is looked at. On a path the API has, the method is simply not one the path
/// allows: 405 with Allow, as for a method httplib knows (TRACE). The route table is public (openapi.yaml) and no
/// route runs, so this needs no token (httplib has not read the headers, so none could be checked). Returns
/// whether it answered.
bool answer_unknown_method(const Request& request, Response& response) {
  if (response.status != 400 || !request.path.empty() || !is_method_token(request.method) ||
      !request.target.starts_with("/") || !request.version.starts_with("HTTP/")) {
    return false;
  }
  const std::string path = request.target.substr(0, request.target.find('?'));
  const RouteMatch match = match_route(request.method, path);
  if (match.allowed.empty()) return false;
  set_error_response(response, ApiError(ErrorCode::method_not_allowed,
                                        quote_request_text(path, 120) + " takes " + joined(match.allowed) +
                                            ", not " + quote_request_text(request.method, 16)));
  response.set_header("Allow", joined(match.allowed));
  // The request's headers (and any body) were not read: nothing after them on this connection is a request.
  close_connection_after_answer(response);
  return true;
}

}  // namespace

struct HttpServer::Impl {
  Backend& backend;
  HttpServerOptions options;
  HttpContext context;
  HttpListener server;

  Impl(Backend& b, HttpServerOptions o) : backend(b), options(std::move(o)), context(b) {
    context.event_keepalive_interval = options.event_keepalive_interval;
    context.max_event_streams = std::max(1, options.threads - 16);
    configure();
    register_routes();
  }

  /// The checks made before a handler runs, before the body is read. Returns true when it answered (an error).
  bool refuse_early(const Request& request, Response& response) {
    // The viewer's files need no token (the page asks for it); they are not API routes (not in openapi.yaml).
    if (find_viewer_asset(request.path)) {
      if (request.method == "GET" || request.method == "HEAD") return false;
      response.set_header("Allow", "GET");
      set_error_response(response, ApiError(ErrorCode::method_not_allowed,
                                            quote_request_text(request.path, 120) + " takes GET, not " +
                                                quote_request_text(request.method, 16)));
      if (declares_body(request)) close_connection_after_answer(response);
      return true;
    }
    const RouteMatch match = match_route(request.method, request.path);
    try {
      if (!options.token.empty() && match.needs_auth) {
        const std::string authorization = request.get_header_value("Authorization");
        if (authorization.empty()) {
          throw ApiError(ErrorCode::unauthenticated, "this server needs \"Authorization: Bearer <token>\"");
        }
        if (!bearer_token_matches(authorization, options.token)) {
          throw ApiError(ErrorCode::unauthenticated, "wrong bearer token");
        }
      }
      if (!match.route && match.allowed.empty()) {
        throw ApiError(ErrorCode::not_found, "no route " + quote_request_text(request.path, 120) +
                                                 " (the routes are listed in proto/openapi.yaml)");
      }
      if (!match.route) {
        response.set_header("Allow", joined(match.allowed));
        throw ApiError(ErrorCode::method_not_allowed, quote_request_text(request.path, 120) + " takes " +
                                                          joined(match.allowed) + ", not " +
                                                          quote_request_text(request.method, 16));
      }
      check_body_size(request, *match.route);
      return false;
    } catch (const ApiError& error) {
      set_error_response(response, error);
      // The body was not read: the client must not send the next request on this connection behind it.
      if (declares_body(request)) close_connection_after_answer(response);
      return true;
    }
  }

  void check_body_size(const Request& request, const HttpRoute& route) {
    const ServiceLimits& limits = backend.config().limits;
    if (route.body == RouteBody::none) {
      if (declares_body(request)) {
        throw ApiError(ErrorCode::invalid_argument, route.method + " " + route.path_template + " takes no request body");
      }
      return;
    }
    if (!request.has_header("Content-Length")) return;  // chunked: the handler counts while it reads
    const std::string text = request.get_header_value("Content-Length");
    uint64_t length = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), length);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
      throw ApiError(ErrorCode::invalid_argument, "Content-Length: " + quote_request_text(text) + " is not a number",
                     "Content-Length");
    }
    const uint64_t limit = route.body == RouteBody::upload ? limits.max_upload_bytes : limits.max_body_bytes;
    if (length > limit) {
      throw ApiError(ErrorCode::payload_too_large, "the body has " + std::to_string(length) +
                                                       " bytes, over this route's limit of " + std::to_string(limit));
    }
  }

  void configure() {
    const ServiceLimits& limits = backend.config().limits;
    const int threads = std::max(4, options.threads);
    server.new_task_queue = [threads] { return new httplib::ThreadPool(size_t(threads)); };
    server.set_read_timeout(limits.request_timeout_seconds, 0);
    server.set_write_timeout(limits.request_timeout_seconds, 0);
    server.set_tcp_nodelay(true);  // events and small JSON answers go out at once
    // httplib's default sets SO_REUSEPORT, with which a second server on the same port would bind too and share
    // the connections; SO_REUSEADDR alone allows a quick restart and refuses a port that is taken.
    server.set_socket_options([](socket_t socket) {
      int yes = 1;
      setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    // httplib's own limit, for what slips past the checks above; routes check theirs.
    server.set_payload_max_length(size_t(std::max(limits.max_upload_bytes, limits.max_body_bytes)));

    server.set_pre_routing_handler([this](const Request& request, Response& response) {
      if (!request_started) {
        request_start = Clock::now();
        request_started = true;
      }
      return refuse_early(request, response) ? HandlerResponse::Handled : HandlerResponse::Unhandled;
    });
    // "Expect: 100-continue" (curl sends it for uploads over 1 MiB): refuse before the client sends the body.
    server.set_expect_100_continue_handler([this](const Request& request, Response& response) {
      request_start = Clock::now();
      request_started = true;
      if (!refuse_early(request, response)) return 100;
      // httplib writes this answer without computing Content-Length (it does on every other path): without it
      // the client could not tell where the error body ends on a kept-alive connection.
      response.set_header("Content-Length", std::to_string(response.body.size()));
      return response.status;
    });
    server.set_error_handler(httplib::Server::HandlerWithResponse([](const Request& request, Response& response) {
      if (!response.body.empty() || response.content_provider_) return HandlerResponse::Unhandled;
      if (answer_unknown_method(request, response)) return HandlerResponse::Handled;
      // httplib's own refusals (a malformed request line or headers, a target over 8 KiB, a body over its limit)
      // leave the rest of the request unread.
      close_connection_after_answer(response);
      std::string message = message_for_status(response.status);
      if (response.status == 400 && request.method.empty()) {
        message = "malformed request line (an unknown HTTP method, or a target that is not a path)";
      }
      response.set_content(error_body(error_code_for_status(response.status), message), "application/json");
      return HandlerResponse::Handled;
    }));
    server.set_exception_handler([](const Request&, Response& response, std::exception_ptr exception) {
      try {
        std::rethrow_exception(exception);
      } catch (const std::exception& error) {
        set_error_response(response, ApiError(ErrorCode::internal, error.what()));
      } catch (...) {
        set_error_response(response, ApiError(ErrorCode::internal, "unknown exception"));
      }
    });
    // Counted just before the answer is written (not in the logger, which runs after): a client that reads
    // /metrics right after an answer sees it counted.
    server.set_post_routing_handler([this](const Request&, Response& response) {
      backend.count_request("http", response.status);
    });
    server.set_logger([this](const Request& request, const Response& response) {
      const double milliseconds =
          request_started ? std::chrono::duration<double, std::milli>(Clock::now() - request_start).count() : -1.0;
      request_started = false;
      if (!options.access_log) return;
      const std::string line = access_log_line(request, response, milliseconds, current_connection_peer()) + "\n";
      std::fwrite(line.data(), 1, line.size(), stderr);  // one write per line: lines of threads do not mix
    });
  }

  // A std::function: the output routes bind the kind of file they serve.
  using PlainHandler = std::function<void(HttpContext&, const Request&, Response&)>;
  using ReadingHandler = void (*)(HttpContext&, const Request&, Response&, const httplib::ContentReader&);

  void add(const HttpRoute& route, PlainHandler handler) {
    httplib::Server::Handler wrapped = [this, handler](const Request& request, Response& response) {
      run_guarded(response, [&] { handler(context, request, response); });
    };
    if (route.method == "GET") {
      server.Get(route.path_regex(), std::move(wrapped));
    } else if (route.method == "DELETE") {
      server.Delete(route.path_regex(), std::move(wrapped));
    } else if (route.method == "POST" && route.body == RouteBody::none) {
      server.Post(route.path_regex(), std::move(wrapped));  // a custom method (":cancel"): no body
    } else {
      throw std::logic_error("no plain handler for " + route.method + " " + route.path_template);
    }
  }

  /// A route that serves one kind of a job's (or a frame's) files.
  using OutputHandler = void (*)(HttpContext&, const Request&, Response&, v1::OutputKind);
  void add_output(const HttpRoute& route, OutputHandler handler, v1::OutputKind kind) {
    add(route, [handler, kind](HttpContext& c, const Request& q, Response& r) { handler(c, q, r, kind); });
  }

  void add_reading(const HttpRoute& route, ReadingHandler handler) {
    if (route.method != "POST") throw std::logic_error("a body route must be POST: " + route.path_template);
    server.Post(route.path_regex(), [this, handler](const Request& request, Response& response,
                                                    const httplib::ContentReader& reader) {
      // Whether the body was read to its end: if not (refused before or while reading), the connection closes
      // after the answer, as what is left of the body would otherwise be read as the next request.
      bool consumed = false;
      const httplib::ContentReader tracking(
          [&](httplib::ContentReceiver receiver) { return consumed = reader(std::move(receiver)); },
          [&](httplib::MultipartContentHeader header, httplib::ContentReceiver receiver) {
            return consumed = reader(std::move(header), std::move(receiver));
          });
      run_guarded(response, [&] { handler(context, request, response, tracking); });
      if (!consumed && declares_body(request)) close_connection_after_answer(response);
    });
  }

  /// Registers every route of http_routes() with its handler: the table is what the server serves. And the
  /// viewer's files.
  void register_routes() {
    for (const ViewerAsset& asset : viewer_assets()) {
      std::string pattern;  // httplib matches a regex: the dot of "app.js" is literal
      for (const char c : asset.path) pattern += c == '.' ? std::string("\\.") : std::string(1, c);
      server.Get(pattern, [&asset](const Request&, Response& response) {
        response.set_content(asset.body.data(), asset.body.size(), std::string(asset.content_type));
        // The bundle's names do not change between builds: the browser asks again each time (a small answer
        // with a new server), rather than running an old viewer against a new API.
        response.set_header("Cache-Control", "no-cache");
        response.set_header("X-Content-Type-Options", "nosniff");
        // Everything the viewer loads comes from this server: no CDN, no inline script. Observable Plot puts
        // <style> elements into its SVG, hence the inline styles.
        response.set_header("Content-Security-Policy",
                            "default-src 'self'; img-src 'self' blob: data:; style-src 'self' 'unsafe-inline'; "
                            "frame-ancestors 'none'");
      });
    }
    for (const HttpRoute& route : http_routes()) {
      switch (route.id) {
        case RouteId::upload_scene: add_reading(route, handle_upload_scene); break;
        case RouteId::list_scenes: add(route, handle_list_scenes); break;
        case RouteId::get_scene: add(route, handle_get_scene); break;
        case RouteId::delete_scene: add(route, handle_delete_scene); break;
        case RouteId::submit_job: add_reading(route, handle_submit_job); break;
        case RouteId::list_jobs: add(route, handle_list_jobs); break;
        case RouteId::get_job: add(route, handle_get_job); break;
        case RouteId::delete_job: add(route, handle_delete_job); break;
        case RouteId::cancel_job: add(route, handle_cancel_job); break;
        case RouteId::requeue_job: add(route, handle_requeue_job); break;
        case RouteId::job_image: add_output(route, handle_job_output, v1::OUTPUT_KIND_EXR); break;
        case RouteId::job_statistics: add_output(route, handle_job_output, v1::OUTPUT_KIND_STATS_JSON); break;
        case RouteId::job_preview: add_output(route, handle_job_output, v1::OUTPUT_KIND_PREVIEW_PNG); break;
        case RouteId::job_events: add(route, handle_job_events); break;
        case RouteId::frame_image: add_output(route, handle_frame_output, v1::OUTPUT_KIND_EXR); break;
        case RouteId::frame_statistics: add_output(route, handle_frame_output, v1::OUTPUT_KIND_STATS_JSON); break;
        case RouteId::frame_preview: add_output(route, handle_frame_output, v1::OUTPUT_KIND_PREVIEW_PNG); break;
        case RouteId::list_methods: add(route, handle_list_methods); break;
        case RouteId::health: add(route, handle_health); break;
        case RouteId::metrics: add(route, handle_metrics); break;
      }
    }
  }
};

HttpServer::HttpServer(Backend& backend, HttpServerOptions options)
    : impl_(std::make_unique<Impl>(backend, std::move(options))) {}

HttpServer::~HttpServer() { stop(); }

int HttpServer::bind(const std::string& host, int port) {
  int bound = port;
  if (port == 0) {
    bound = impl_->server.bind_to_any_port(host);
  } else if (!impl_->server.bind_to_port(host, port)) {
    bound = -1;
  }
  if (bound <= 0) throw std::runtime_error("cannot listen for HTTP on " + host + ":" + std::to_string(port));
  impl_->server.widen_backlog();
  return bound;
}

void HttpServer::run() { impl_->server.listen_after_bind(); }

void HttpServer::stop() {
  impl_->context.stopping.store(true);
  impl_->server.stop();
}

}  // namespace dacrt::server
