#pragma once
// For the bench's parser tests: parse_bench_options refuses `args` with a message containing `named`.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bench_options.h"

namespace dacrt::bench {

inline void expect_refused(const std::vector<std::string>& args, const std::string& named) {
  try {
    parse_bench_options(args);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    return;
  }
  ADD_FAILURE() << "accepted " << args[0];
}

}  // namespace dacrt::bench
