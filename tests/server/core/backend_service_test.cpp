// Discovery, health and metrics of the in-process Backend.

#include <gtest/gtest.h>

#include <set>

#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

TEST(BackendService, MethodsListEveryParameterWithDefaultsAndLimits) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_bounces = 12;
  Backend backend(config);
  const v1::ListMethodsResponse methods = backend.methods();
  std::set<std::string> names;
  for (const v1::Method& method : methods.methods()) {
    names.insert(method.name());
    EXPECT_FALSE(method.description().empty());
    EXPECT_FALSE(method.paper().empty());
    std::map<std::string, v1::MethodParameter> parameters;
    for (const v1::MethodParameter& p : method.parameters()) parameters[p.name()] = p;
    for (const char* field : {"sceneId", "width", "height", "spp", "bounces", "method", "seed", "threads", "camera",
                              "environment", "aovs", "clientToken"}) {
      EXPECT_TRUE(parameters.contains(field)) << method.name() << " lacks " << field;
    }
    EXPECT_EQ(parameters["width"].default_value(), "512");
    EXPECT_EQ(parameters["width"].maximum(), "8192");
    EXPECT_EQ(parameters["spp"].default_value(), "16");
    EXPECT_EQ(parameters["bounces"].default_value(), "4");
    EXPECT_EQ(parameters["bounces"].maximum(), "12");
    EXPECT_EQ(parameters["method"].default_value(), "ours");
    EXPECT_EQ(parameters["seed"].default_value(), "1");
    EXPECT_EQ(parameters["threads"].default_value(), "0");
    EXPECT_EQ(parameters["aovs"].default_value(), "false");
  }
  EXPECT_EQ(names, (std::set<std::string>{"afra", "ours", "embree"}));
}

TEST(BackendService, HealthyWhileRunning) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  EXPECT_TRUE(backend.healthy());
}

TEST(BackendService, MetricsCountJobsRaysAndRequests) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string id = backend.submit_job(tiny_job()).job.id();
  const v1::Job job = wait_until_final(backend, id);
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
  backend.count_request("http", 200);
  backend.count_request("http", 200);
  backend.count_request("grpc", 5);
  const std::string text = backend.metrics_text();
  const auto has = [&](const std::string& line) {
    EXPECT_NE(text.find(line + "\n"), std::string::npos) << "no line '" << line << "' in:\n" << text;
  };
  has("dacrt_jobs{state=\"succeeded\"} 1");
  has("dacrt_jobs{state=\"queued\"} 0");
  has("dacrt_jobs{state=\"running\"} 0");
  has("dacrt_jobs{state=\"cancelling\"} 0");
  has("dacrt_jobs_finished_total{state=\"cancelled\"} 0");
  has("dacrt_jobs_submitted_total 1");
  has("dacrt_jobs_finished_total{state=\"succeeded\"} 1");
  has("dacrt_rays_traced_total{method=\"ours\"} " + std::to_string(job.statistics().rays()));
  has("dacrt_rays_traced_total{method=\"afra\"} 0");
  has("dacrt_renders_total{method=\"ours\"} 1");
  has("dacrt_scenes 1");
  has("dacrt_queue_capacity 256");
  has("dacrt_requests_total{transport=\"http\",code=\"200\"} 2");
  has("dacrt_requests_total{transport=\"grpc\",code=\"5\"} 1");
  has("dacrt_healthy 1");
  has("# TYPE dacrt_render_seconds_total counter");
  has("# TYPE dacrt_jobs gauge");
  EXPECT_NE(text.find("dacrt_render_seconds_total{method=\"ours\"} "), std::string::npos);
  // Every sample line is "name{labels} value" or "name value" with a number.
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.rfind(' ');
    ASSERT_NE(space, std::string::npos) << line;
    size_t used = 0;
    std::stod(line.substr(space + 1), &used);
    EXPECT_EQ(used, line.size() - space - 1) << line;
  }
}

}  // namespace
}  // namespace dacrt::server::testing
