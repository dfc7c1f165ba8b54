// dacrt-merge: merges the partial renders of one job (dacrt-render --sample-begin/--sample-count, e.g. one per
// Ray task) into the image and statistics of all its samples.

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/merge_command.h"
#include "image/image.h"
#include "output/render_merge.h"
#include "output/render_output.h"

int main(int argc, char** argv) {
  using namespace dacrt;
  const std::vector<std::string> args(argv + 1, argv + argc);
  cli::MergeOptions options;
  try {
    options = cli::parse_merge_options(args);
    if (options.help) {
      std::fputs(cli::merge_usage().c_str(), stdout);
      return 0;
    }
    if (options.version) {
      std::printf("dacrt-merge %s\n", output::dacrt_version().c_str());
      return 0;
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "dacrt-merge: %s\n(dacrt-merge --help lists the options)\n", e.what());
    return 2;
  }
  try {
    const std::string written = cli::run_merge(options);
    std::printf("merged %zu parts; wrote %s\n", options.parts.size(), written.c_str());
    return 0;
  } catch (const output::MergeError& e) {
    std::fprintf(stderr, "dacrt-merge: cannot merge: %s\n", e.what());
    return 2;
  } catch (const ImageError& e) {
    std::fprintf(stderr, "dacrt-merge: image error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dacrt-merge: error: %s\n", e.what());
    return 1;
  }
}
