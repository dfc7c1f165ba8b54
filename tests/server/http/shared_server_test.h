#pragma once
// A test suite that shares one real dacrt-server (started once per suite: each start binds ports and opens a
// data folder), printing the server's output when a test of the suite fails. Suite names its arguments:
//   class HttpThings : public SharedServerTest<HttpThings> {
//    public:
//     static std::vector<std::string> server_arguments() { return {"--workers", "1"}; }
//   };

#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {

template <class Suite>
class SharedServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new testing::TemporaryFolder();
    server_ = new testing::ServerProcess(folder_->path() + "/data", Suite::server_arguments());
  }
  static void TearDownTestSuite() {
    delete server_;
    delete folder_;
    server_ = nullptr;
    folder_ = nullptr;
  }
  void TearDown() override {
    if (HasFailure()) std::cerr << "server output:\n" << server_->output();
  }
  HttpTestClient client() { return HttpTestClient(server_->http_port()); }

  static inline testing::TemporaryFolder* folder_ = nullptr;
  static inline testing::ServerProcess* server_ = nullptr;
};

}  // namespace dacrt::server::http_testing
