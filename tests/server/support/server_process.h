#pragma once
// The real dacrt-server binary as a child process on free ports, for tests that talk to it as clients do (the
// cpp-httplib test fixture's idea: a real server, real clients, then stop), and that kill it with SIGKILL.

#include <sys/types.h>

#include <string>
#include <vector>

namespace dacrt::server::testing {

class ServerProcess {
 public:
  /// Guards against a hang, not measures: a start or a stop takes about a second even on a loaded machine.
  static constexpr int kStartGuardSeconds = 60;
  static constexpr int kStopGuardSeconds = 60;

  /// Starts DACRT_SERVER_EXE with --listen 127.0.0.1:0 --grpc-listen 127.0.0.1:0 --data-dir data_dir plus
  /// `extra_args`, and waits (up to kStartGuardSeconds) for its "dacrt-server: listening http=HOST:PORT
  /// grpc=HOST:PORT" line on stdout. Throws std::runtime_error with the server's output when it exits or times
  /// out first.
  ServerProcess(const std::string& data_dir, const std::vector<std::string>& extra_args = {});
  /// Stops the server (SIGTERM, then SIGKILL after kStopGuardSeconds) if it still runs.
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int http_port() const { return http_port_; }
  int grpc_port() const { return grpc_port_; }
  std::string grpc_target() const { return "127.0.0.1:" + std::to_string(grpc_port_); }
  pid_t pid() const { return pid_; }

  /// SIGKILL, then waits for the process (what a crash or `kill -9` does).
  void kill_hard();
  /// SIGTERM and waits (up to kStopGuardSeconds, then SIGKILL); returns the exit status (as from waitpid's
  /// WEXITSTATUS, or -1).
  int stop();
  bool running() const;
  /// Everything the server wrote to stdout and stderr so far (for failure messages).
  std::string output() const;

 private:
  pid_t pid_ = -1;
  int http_port_ = 0;
  int grpc_port_ = 0;
  std::string output_path_;
};

/// A fresh empty folder under the system's temporary folder, removed with everything in it by the destructor.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace dacrt::server::testing
