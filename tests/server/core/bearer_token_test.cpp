// The bearer token comparison both transports use (the header and metadata paths themselves are tested against
// the server in http_auth_test.cpp and grpc_errors_test.cpp).
#include "server/core/bearer_token.h"

#include <gtest/gtest.h>

namespace dacrt::server {
namespace {

TEST(BearerToken, ConstantTimeEqualComparesWholeStrings) {
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("s3cret", "s3cret"));
  EXPECT_FALSE(constant_time_equal("s3cret", "s3creT"));
  EXPECT_FALSE(constant_time_equal("s3cret", "s3cre"));    // a prefix is not equal
  EXPECT_FALSE(constant_time_equal("s3cre", "s3cret"));
  EXPECT_FALSE(constant_time_equal("", "x"));
  EXPECT_FALSE(constant_time_equal(std::string_view("a\0b", 3), std::string_view("a\0c", 3)));
  EXPECT_TRUE(constant_time_equal(std::string_view("a\0b", 3), std::string_view("a\0b", 3)));
}

TEST(BearerToken, BearerSchemeInAnyCaseThenTheExactToken) {
  EXPECT_TRUE(bearer_token_matches("Bearer t0ken", "t0ken"));
  EXPECT_TRUE(bearer_token_matches("bearer t0ken", "t0ken"));
  EXPECT_TRUE(bearer_token_matches("BEARER t0ken", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearer t0ken ", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearer  t0ken", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Basic t0ken", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("t0ken", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearer", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearer ", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearert0ken", "t0ken"));
  EXPECT_FALSE(bearer_token_matches("Bearer T0KEN", "t0ken"));
}

}  // namespace
}  // namespace dacrt::server
