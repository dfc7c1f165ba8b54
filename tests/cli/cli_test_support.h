#pragma once
// Runs the built dacrt-render (its path comes from the DACRT_RENDER_EXE compile definition) in a shell and
// captures its exit status, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene_test_support.h"

namespace dacrt::cli_testing {

struct CliRun {
  int exit_status = -1;  ///< the process's exit status; -1 when it died of a signal
  std::string out, err;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Single quotes keep every byte literal in sh; a quote inside becomes '\''.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs the program `exe` with `args`, its working folder `dir` (relative output paths land there).
inline CliRun run_program(const std::string& exe, const scene_testing::TempDir& dir,
                          const std::vector<std::string>& args) {
  std::string command = "cd " + shell_quote(dir.file("")) + " && " + shell_quote(exe);
  for (const std::string& a : args) command += " " + shell_quote(a);
  const std::string out = dir.file("cli.stdout"), err = dir.file("cli.stderr");
  command += " > " + shell_quote(out) + " 2> " + shell_quote(err) + " < /dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  if (status != -1 && WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
  run.out = read_text(out);
  run.err = read_text(err);
  return run;
}

/// Runs dacrt-render with `args` in `dir`.
inline CliRun run_cli(const scene_testing::TempDir& dir, const std::vector<std::string>& args) {
  return run_program(DACRT_RENDER_EXE, dir, args);
}

/// The arguments of a small, fast render of the default scene: Cornell box, 32x32, 4 spp, 3 bounces.
inline std::vector<std::string> small_job(std::vector<std::string> more = {}) {
  std::vector<std::string> args{"--width", "32", "--height", "32", "--spp", "4", "--bounces", "3", "--seed", "7",
                                "--threads", "2"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

/// `args` with the value after `option` replaced (every option may be given only once).
inline std::vector<std::string> with_value(std::vector<std::string> args, const std::string& option,
                                           const std::string& value) {
  for (size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == option) args[i + 1] = value;
  }
  return args;
}

inline nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

}  // namespace dacrt::cli_testing
