// The server fixes glibc's mmap threshold (heap_policy.h) unless the environment sets one itself.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <optional>
#include <string>

#include "server/core/heap_policy.h"

namespace dacrt::server::testing {
namespace {

/// Sets an environment variable for one scope and puts the old value back.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, const char* value) : name_(name) {
    if (const char* old = getenv(name)) old_ = old;
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedVariable() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(HeapPolicy, FixesTheThresholdUnlessTheEnvironmentSetsOne) {
#if defined(__GLIBC__)
  {
    ScopedVariable variable("MALLOC_MMAP_THRESHOLD_", nullptr);
    ScopedVariable tunables("GLIBC_TUNABLES", nullptr);
    EXPECT_TRUE(use_fixed_mmap_threshold());
  }
  {
    ScopedVariable variable("MALLOC_MMAP_THRESHOLD_", "1048576");
    EXPECT_FALSE(use_fixed_mmap_threshold());
  }
  {
    ScopedVariable variable("MALLOC_MMAP_THRESHOLD_", nullptr);
    ScopedVariable tunables("GLIBC_TUNABLES", "glibc.malloc.mmap_threshold=1048576");
    EXPECT_FALSE(use_fixed_mmap_threshold());
  }
#else
  GTEST_SKIP() << "not glibc: the server leaves the allocator as it is";
#endif
}

}  // namespace
}  // namespace dacrt::server::testing
