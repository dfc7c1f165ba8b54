#pragma once
// For the bench's parser tests: parse_bench_options refuses `args` with a message containing `named`; and any
// call refused with std::invalid_argument naming what it must.

#include <gtest/gtest.h>

#include <functional>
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

/// `call` throws std::invalid_argument whose message contains `named`.
inline void expect_invalid_argument(const std::function<void()>& call, const std::string& named) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    return;
  }
  ADD_FAILURE() << "accepted; expected a refusal naming '" << named << "'";
}

}  // namespace dacrt::bench
