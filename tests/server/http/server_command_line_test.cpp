// dacrt-server's command line: --help, bad arguments refused with a message naming them and exit status 2, and
// a graceful stop (exit 0) on SIGTERM.
#include <sys/wait.h>

#include <cstdio>

#include <gtest/gtest.h>

#include "server/core/service_config.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server {
namespace {

struct CommandResult {
  int exit_status = -1;
  std::string output;  ///< stdout and stderr together
};

CommandResult run_server_binary(const std::string& arguments) {
  const std::string command = std::string("env -u DACRT_SERVER_TOKEN ") + DACRT_SERVER_EXE + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (const size_t n = fread(buffer, 1, sizeof buffer, pipe)) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST(ServerCommandLine, HelpListsTheOptions) {
  const CommandResult help = run_server_binary("--help");
  EXPECT_EQ(help.exit_status, 0) << help.output;
  for (const char* option : {"--listen", "--grpc-listen", "--data-dir", "--token", "--workers", "--max-upload-mb",
                             "--max-upload-files", "--max-texture-pixels", "--max-texture-mb", "--max-queued-jobs",
                             "--request-timeout", "--keep-finished-jobs", "--keep-days", "DACRT_SERVER_TOKEN"}) {
    EXPECT_NE(help.output.find(option), std::string::npos) << option;
  }
}

TEST(ServerCommandLine, HelpShowsTheDefaultsTheServerStartsWith) {
  const CommandResult help = run_server_binary("--help");
  ASSERT_EQ(help.exit_status, 0) << help.output;
  const ServiceLimits limits;
  for (const std::string& shown :
       {std::string("(default: 127.0.0.1:8080)"), std::string("(default: 127.0.0.1:50051)"),
        "(default: " + std::to_string(limits.max_pixel_samples) + ")",
        "(default: " + std::to_string(limits.max_upload_bytes >> 20) + ")",
        "(default: " + std::to_string(limits.request_timeout_seconds) + ")", std::string("[1, 256]")}) {
    EXPECT_NE(help.output.find(shown), std::string::npos) << shown << "\n" << help.output;
  }
}

TEST(ServerCommandLine, BadArgumentsAreNamedAndExitWithStatus2) {
  testing::TemporaryFolder folder;
  const std::string data = "--data-dir '" + folder.path() + "/data'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "--data-dir"},
      {data + " --workers 0", "--workers"},
      {data + " --workers many", "--workers"},
      {data + " --workers", "--workers"},
      {data + " --threads-per-job -1", "--threads-per-job"},
      {data + " --listen localhost", "--listen"},
      {data + " --listen 127.0.0.1:70000", "--listen"},
      {data + " --listen :8080", "--listen"},
      {data + " --grpc-listen 127.0.0.1:x", "--grpc-listen"},
      {data + " --max-upload-mb 0", "--max-upload-mb"},
      {data + " --max-upload-files 0", "--max-upload-files"},
      {data + " --max-texture-pixels 268435457", "--max-texture-pixels"},
      {data + " --max-texture-mb 0", "--max-texture-mb"},
      {data + " --max-queued-jobs 99999999999", "--max-queued-jobs"},
      {data + " --max-pixel-samples 0", "--max-pixel-samples"},
      {data + " --max-bounces 65", "--max-bounces"},
      {data + " --request-timeout 0", "--request-timeout"},
      {data + " --keep-finished-jobs -1", "--keep-finished-jobs"},
      {data + " --keep-finished-jobs some", "--keep-finished-jobs"},
      {data + " --keep-days 36501", "--keep-days"},
      {data + " --keep-days", "--keep-days"},
      // The default image (512 x 512 at 1 spp) over the sample limit: a default the server would refuse.
      {data + " --max-pixel-samples 1000", "--max-pixel-samples"},
      {data + " --token ''", "--token"},
      {data + " --token 'has space'", "--token"},
      {data + " --bogus", "--bogus"},
      {data + " stray", "stray"},
  };
  for (const auto& [arguments, named] : cases) {
    const CommandResult result = run_server_binary(arguments);
    EXPECT_EQ(result.exit_status, 2) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(named), std::string::npos) << arguments << "\n" << result.output;
  }
}

TEST(ServerCommandLine, SigtermStopsTheServerWithStatus0) {
  testing::TemporaryFolder folder;
  // --option=value works, and a repeated option takes its last value (ServerProcess already gave --listen).
  testing::ServerProcess server(folder.path() + "/data", {"--workers=1", "--request-timeout=5", "--listen", "127.0.0.1:0"});
  EXPECT_TRUE(server.running());
  EXPECT_EQ(server.stop(), 0) << server.output();
  EXPECT_FALSE(server.running());
}

TEST(ServerCommandLine, TakenPortIsAnErrorNotAHang) {
  testing::TemporaryFolder folder;
  testing::ServerProcess first(folder.path() + "/one");
  const CommandResult second = run_server_binary("--data-dir '" + folder.path() + "/two' --listen 127.0.0.1:" +
                                                 std::to_string(first.http_port()) + " --grpc-listen 127.0.0.1:0");
  EXPECT_NE(second.exit_status, 0) << second.output;
  EXPECT_NE(second.output.find(std::to_string(first.http_port())), std::string::npos) << second.output;
}

}  // namespace
}  // namespace dacrt::server
