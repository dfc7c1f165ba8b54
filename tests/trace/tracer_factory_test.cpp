// make_tracer: every advertised name builds a working tracer of that name, the DACRT names set their mechanism
// switches, and bad names and bad options are refused with std::invalid_argument messages that say what is wrong.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dacrt/dacrt_tracer.h"
#include "trace/tracer.h"

namespace dacrt {
namespace {

/// The message of the std::invalid_argument that `make` throws, or "" (and a test failure) if it throws none.
std::string invalid_argument_message(const std::function<void()>& make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument was thrown";
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(TracerFactory, EveryNameMakesAWorkingTracerOfThatName) {
  const std::vector<std::string> names = tracer_names();
  for (const char* expected : {"naive", "afra", "ours", "embree"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected << " is not offered";
  }
  // One triangle in z = 0 and one ray straight down onto it from z = 2.
  TriangleMesh mesh;
  mesh.add_triangle({-1.f, -1.f, 0.f}, {1.f, -1.f, 0.f}, {0.f, 1.f, 0.f});
  RayStream rays;
  rays.push_back({0.f, 0.f, 2.f}, {0.f, 0.f, -1.f});
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const auto tracer = make_tracer(name);
    ASSERT_NE(tracer, nullptr);
    EXPECT_EQ(tracer->name(), name);
    tracer->set_scene(mesh);
    HitStream hits;
    tracer->trace_closest(rays, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits.prim[0], 0u);
    EXPECT_FLOAT_EQ(hits.t[0], 2.f);
  }
}

TEST(TracerFactory, DacrtNamesSetTheirMechanismsUnlessKept) {
  TracerOptions options;
  options.dacrt.ray_sampled_split_cost = true;  // a mix that neither name means
  options.dacrt.skip_filtering = false;
  const auto config_of = [&](const char* name, bool keep) {
    const auto tracer = make_tracer(name, options, keep);
    const auto* dacrt = dynamic_cast<const DacrtTracer*>(tracer.get());
    EXPECT_NE(dacrt, nullptr) << name << " is not a DacrtTracer";
    return dacrt ? dacrt->config() : DacrtConfig{};
  };
  const DacrtConfig afra = config_of("afra", false), ours = config_of("ours", false);
  EXPECT_FALSE(afra.ray_sampled_split_cost || afra.sampled_traversal_order || afra.skip_filtering);
  EXPECT_TRUE(ours.ray_sampled_split_cost && ours.sampled_traversal_order && ours.skip_filtering);
  for (const char* name : {"afra", "ours"}) {
    const DacrtConfig kept = config_of(name, true);
    EXPECT_TRUE(kept.ray_sampled_split_cost) << name;
    EXPECT_FALSE(kept.sampled_traversal_order) << name;
    EXPECT_FALSE(kept.skip_filtering) << name;
  }
}

TEST(TracerFactory, UnknownNameThrowsListingTheValidNames) {
  for (const char* bad : {"", "Naive", "bvh", "ours "}) {
    const std::string message = invalid_argument_message([&] { make_tracer(bad); });
    EXPECT_TRUE(contains(message, std::string("'") + bad + "'")) << message;
    for (const std::string& name : tracer_names()) EXPECT_TRUE(contains(message, name)) << message;
  }
}

TEST(TracerFactory, InvalidConfigValuesThrowNamingTheField) {
  struct Bad {
    const char* field;
    std::function<void(TracerOptions&)> apply;
  };
  const Bad bad_values[] = {
      {"bin_count", [](TracerOptions& o) { o.dacrt.bin_count = 1; }},
      {"sample_count", [](TracerOptions& o) { o.dacrt.sample_count = 0; }},
      {"threads", [](TracerOptions& o) { o.threads = 0; }},
  };
  for (const Bad& bad : bad_values) {
    TracerOptions options;
    bad.apply(options);
    for (const char* name : {"afra", "ours"}) {
      const std::string message = invalid_argument_message([&] { make_tracer(name, options); });
      EXPECT_TRUE(contains(message, bad.field)) << name << ": " << message;
    }
  }
  // Thread counts apply to every method, not only the DACRT ones.
  TracerOptions no_threads;
  no_threads.threads = 0;
  for (const char* name : {"naive", "embree"}) {
    const std::string message = invalid_argument_message([&] { make_tracer(name, no_threads); });
    EXPECT_TRUE(contains(message, "threads")) << name << ": " << message;
  }
}

}  // namespace
}  // namespace dacrt
