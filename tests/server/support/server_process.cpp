// ServerProcess: fork + exec of the real dacrt-server, its stdout and stderr in a temporary log file that the
// constructor polls for the "listening" line (the only way to learn the ports it picked with port 0).
#include "tests/server/support/server_process.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

extern char** environ;

namespace dacrt::server::testing {
namespace {

using Clock = std::chrono::steady_clock;

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The child's environment: ours without DACRT_SERVER_TOKEN, so that a token set in the shell running the tests
/// cannot turn on auth for servers that did not ask for it (tests pass --token explicitly).
std::vector<std::string> child_environment() {
  std::vector<std::string> entries;
  for (char** entry = environ; entry && *entry; ++entry) {
    if (std::strncmp(*entry, "DACRT_SERVER_TOKEN=", 19) != 0) entries.emplace_back(*entry);
  }
  return entries;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

/// Waits up to `timeout` for `pid` to exit; reaps it and returns its waitpid status, or nullopt if it still runs.
std::optional<int> wait_for_exit(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0) return 0;  // not our child any more (already reaped): treat as gone
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

ServerProcess::ServerProcess(const std::string& data_dir, const std::vector<std::string>& extra_args) {
  char log_template[] = "/tmp/dacrt-server-XXXXXX.log";
  const int log_fd = mkstemps(log_template, 4);
  if (log_fd < 0) throw std::system_error(errno, std::generic_category(), "cannot create the server log file");
  output_path_ = log_template;

  std::vector<std::string> args{DACRT_SERVER_EXE, "--listen",   "127.0.0.1:0", "--grpc-listen",
                                "127.0.0.1:0",    "--data-dir", data_dir};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<std::string> environment = child_environment();
  // Everything the child needs is prepared before fork(): between fork and exec only async-signal-safe calls.
  std::vector<char*> argv = c_strings(args);
  std::vector<char*> envp = c_strings(environment);
  const pid_t parent = getpid();

  pid_ = fork();
  if (pid_ < 0) {
    close(log_fd);
    throw std::system_error(errno, std::generic_category(), "fork");
  }
  if (pid_ == 0) {
    // A crashed or killed test binary must not leave servers behind. (The signal comes when the forking thread
    // ends: tests start servers from the test's own thread.)
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    close_range(3, ~0U, 0);  // no test sockets or files leak into the server
    execve(argv[0], argv.data(), envp.data());
    const char message[] = "ServerProcess: execve of the server binary failed\n";
    [[maybe_unused]] const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
    _exit(127);
  }
  close(log_fd);

  // The server prints its line once both listeners are bound: poll the log for it (the deadline is a guard against
  // a server that hangs, far beyond a start on a loaded machine).
  static const std::regex listening(R"(dacrt-server: listening http=\S+:(\d+) grpc=\S+:(\d+)\n)");
  const auto deadline = Clock::now() + std::chrono::seconds(kStartGuardSeconds);
  while (true) {
    const std::string text = read_whole_file(output_path_);
    std::smatch match;
    if (std::regex_search(text, match, listening)) {
      http_port_ = std::stoi(match[1].str());
      grpc_port_ = std::stoi(match[2].str());
      return;
    }
    if (const auto status = wait_for_exit(pid_, std::chrono::milliseconds(0))) {
      pid_ = -1;
      const int code = WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
      std::filesystem::remove(output_path_);
      throw std::runtime_error("dacrt-server exited (status " + std::to_string(code) +
                               ") before listening; its output:\n" + text);
    }
    if (Clock::now() >= deadline) {
      kill_hard();
      std::filesystem::remove(output_path_);
      throw std::runtime_error("dacrt-server did not print its listening line within " +
                               std::to_string(kStartGuardSeconds) + " s; its output:\n" + text);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) stop();
  std::error_code ignored;
  std::filesystem::remove(output_path_, ignored);
}

void ServerProcess::kill_hard() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;  // reaped: the number may be reused, never signal it again
}

int ServerProcess::stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  std::optional<int> status = wait_for_exit(pid_, std::chrono::seconds(kStopGuardSeconds));
  if (!status) {
    kill_hard();
    return -1;
  }
  pid_ = -1;
  return WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}

bool ServerProcess::running() const {
  if (pid_ <= 0) return false;
  // WNOWAIT: look without reaping, so that stop() still gets the exit status.
  siginfo_t info{};
  if (waitid(P_PID, id_t(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return false;
  return info.si_pid == 0;
}

std::string ServerProcess::output() const { return read_whole_file(output_path_); }

TemporaryFolder::TemporaryFolder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "dacrt-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    throw std::system_error(errno, std::generic_category(), "cannot create a temporary folder");
  }
  path_ = pattern;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace dacrt::server::testing
