// dacrt-server: the render service. main() only wires things up (route_guide's server main): parse the command
// line, open the Backend on the data folder, start the HTTP server on a thread and the gRPC server, print the one
// "listening" line, then wait for SIGTERM or SIGINT and stop both before the Backend goes.
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/server.h>

#include "server/core/backend.h"
#include "server/core/heap_policy.h"
#include "server/grpc/grpc_service.h"
#include "server/http/http_server.h"
#include "server/server_options.h"

namespace {

using namespace dacrt::server;

/// Stops the HTTP server and joins its thread on every way out of run_server(), exceptions included.
class HttpThread {
 public:
  explicit HttpThread(HttpServer& server) : server_(server), thread_([&server] { server.run(); }) {}
  ~HttpThread() {
    server_.stop();
    thread_.join();
  }

 private:
  HttpServer& server_;
  std::thread thread_;
};

int run_server(const ServerOptions& options, const sigset_t& stop_signals) {
  Backend backend(options.config);
  HttpServerOptions http_options;
  http_options.token = options.token;
  HttpServer http(backend, http_options);
  const int http_port = http.bind(options.http.host, options.http.port);
  HttpThread http_thread(http);

  int grpc_port = 0;
  std::unique_ptr<grpc::Server> grpc =
      start_grpc_server(backend, options.grpc.to_string(), options.token, &grpc_port);
  if (!grpc) throw std::runtime_error("cannot listen for gRPC on " + options.grpc.to_string());

  std::printf("dacrt-server: listening http=%s grpc=%s\n", options.http.to_string(http_port).c_str(),
              options.grpc.to_string(grpc_port).c_str());
  std::fflush(stdout);

  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  std::fprintf(stderr, "dacrt-server: %s, stopping\n", signal_number == SIGINT ? "SIGINT" : "SIGTERM");

  // gRPC first gets a short grace period for calls in flight (watch streams are cut after it), then HTTP stops
  // (HttpThread), then the Backend stops running renders, which stay queued on disk for the next start (jobs their
  // clients were cancelling end CANCELLED instead).
  grpc->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  grpc->Wait();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread: render buffers in mappings of their own, so that memory does not grow with the jobs.
  dacrt::server::use_fixed_mmap_threshold();
  const std::vector<std::string> args(argv + 1, argv + argc);
  ServerOptions options;
  try {
    options = parse_server_options(args, std::getenv("DACRT_SERVER_TOKEN"));
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "dacrt-server: %s\n(dacrt-server --help lists the options)\n", error.what());
    return 2;
  }
  if (options.help) {
    std::fputs(server_usage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("dacrt-server %s\n", DACRT_VERSION);
    return 0;
  }

  // Block the stop signals before any thread exists, so that every thread inherits the mask and only sigwait()
  // in run_server() sees them. A client that goes away must not kill the server with SIGPIPE.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);

  try {
    return run_server(options, stop_signals);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "dacrt-server: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "dacrt-server: %s\n", error.what());
    return 1;
  }
}
