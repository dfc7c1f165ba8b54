// The bearer token check: the scheme in any case, the token exactly.
#include <gtest/gtest.h>

#include "server/http/bearer_auth.h"

namespace dacrt::server {
namespace {

TEST(BearerAuth, AcceptsOnlyTheExactToken) {
  EXPECT_TRUE(bearer_token_matches("Bearer abc", "abc"));
  EXPECT_TRUE(bearer_token_matches("bearer abc", "abc"));
  EXPECT_TRUE(bearer_token_matches("BEARER abc", "abc"));
  for (const char* header : {"", "Bearer", "Bearer ", "Bearer ab", "Bearer abcd", "Bearer ABC", "Basic abc", "abc",
                             "Bearer  abc", "Bearerabc"}) {
    EXPECT_FALSE(bearer_token_matches(header, "abc")) << header;
  }
}

TEST(BearerAuth, ConstantTimeEqualCompares) {
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("token", "token"));
  EXPECT_FALSE(constant_time_equal("token", "tokem"));
  EXPECT_FALSE(constant_time_equal("token", "toke"));
  EXPECT_FALSE(constant_time_equal(std::string("a\0b", 3), std::string("a\0c", 3)));
}

}  // namespace
}  // namespace dacrt::server
