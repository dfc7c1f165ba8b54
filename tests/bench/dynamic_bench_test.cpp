// The dynamic benchmark end to end (dacrt-bench --frames) on a tiny animated glTF written here: every frame is
// posed and traced by afra, ours, embree and embree-refit, the DACRT methods agree bit for bit and Embree's
// hits carry no mismatch, the first frame's camera is kept, and the JSON report has every frame, size, kind
// and method with its times, the medians and the crossovers. Answers only: no timing is checked.

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_option_refusal.h"
#include "bench_options.h"
#include "dynamic_bench.h"
#include "dynamic_report_json.h"
#include "scene/scene_test_support.h"
#include "support/test_scenes.h"

namespace dacrt::bench {
namespace {

using namespace scene_testing;

/// A floor and, above it, a box that slides along x and turns over one second (LINEAR translation and
/// rotation channels): the moving part's triangles move against the static ones.
std::string write_animated_boxes(const TempDir& dir) {
  GltfWriter w;
  std::vector<Vec3f> box;
  std::vector<uint32_t> box_indices;
  for (int i = 0; i < 8; ++i) box.push_back({i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f});
  for (const auto& q : std::vector<std::array<uint32_t, 4>>{
           {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    box_indices.insert(box_indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  }
  const int box_mesh = w.add_mesh(w.add_positions(box), w.add_indices(box_indices));
  const std::vector<Vec3f> floor{{-3, -1, -3}, {3, -1, -3}, {3, -1, 3}, {-3, -1, 3}};
  const std::vector<uint32_t> floor_indices{0, 2, 1, 0, 3, 2};
  const int floor_mesh = w.add_mesh(w.add_positions(floor), w.add_indices(floor_indices));
  const int moving = w.add_node({{"mesh", box_mesh}});
  const int still = w.add_node({{"mesh", floor_mesh}});
  w.set_scene({moving, still});
  const std::vector<float> times{0.f, 1.f};
  const std::vector<float> shift{-1.f, 0.f, 0.f, 1.f, 0.5f, 0.f};
  const std::vector<float> turn{0.f, 0.f, 0.f, 1.f, 0.f, 0.7071068f, 0.f, 0.7071068f};
  const auto accessor = [&](const std::vector<float>& v, const char* type, size_t per) {
    return w.add_accessor(w.add_view(v.data(), v.size() * 4), kFloat, v.size() / per, type);
  };
  const int input = accessor(times, "SCALAR", 1);
  w.doc["accessors"][input]["min"] = {0.0};
  w.doc["accessors"][input]["max"] = {1.0};
  w.doc["animations"] = nlohmann::json::array(
      {{{"name", "slide"},
        {"samplers", {{{"input", input}, {"output", accessor(shift, "VEC3", 3)}, {"interpolation", "LINEAR"}},
                      {{"input", input}, {"output", accessor(turn, "VEC4", 4)}, {"interpolation", "LINEAR"}}}},
        {"channels", {{{"sampler", 0}, {"target", {{"node", moving}, {"path", "translation"}}}},
                      {{"sampler", 1}, {"target", {{"node", moving}, {"path", "rotation"}}}}}}}});
  return w.write_embedded(dir, "boxes.gltf");
}

TEST(DynamicBench, EveryFrameEveryMethodAgreesAndTheReportIsComplete) {
  TempDir dir;
  const std::string scene = write_animated_boxes(dir);
  const std::string json_path = dir.file("dynamic.json");
  const BenchOptions options = parse_bench_options({"--scene", scene, "--frames", "0-24:8", "--sizes", "16,32",
                                                    "--repeat", "1", "--json", json_path, "--animation", "slide"});
  std::ostringstream log;
  const DynamicRun run = run_dynamic_benchmark(options, log);
  EXPECT_EQ(run.dacrt_disagreements, 0u) << log.str();
  EXPECT_EQ(run.embree_mismatches, 0u) << log.str();
  EXPECT_EQ(run.animation, "0 'slide'");
  EXPECT_EQ(run.triangles, 14u);
  ASSERT_EQ(run.frames.size(), 4u);  // 0, 8, 16, 24
  std::set<uint64_t> primary_hits;
  for (const FrameMeasurement& f : run.frames) {
    EXPECT_DOUBLE_EQ(f.time_s, f.frame / 24.0);
    ASSERT_EQ(f.results.size(), 2u * 2u * 4u);  // sizes x kinds x methods
    for (const BenchResult& r : f.results) {
      EXPECT_EQ(r.triangles, 14u);
      if (r.method != "afra") {
        EXPECT_EQ(r.reference, "afra");
        EXPECT_EQ(r.mismatches + r.t_mismatches, 0u) << r.method << " frame " << f.frame;
      }
      if (r.method == "ours") {
        EXPECT_EQ(r.identical, r.rays) << "frame " << f.frame;
      }
      if (r.kind == "primary" && r.size == 32 && r.method == "afra") primary_hits.insert(r.hits);
    }
  }
  // The camera stays while the box slides and turns: the camera rays that hit it change from frame to frame.
  EXPECT_GT(primary_hits.size(), 1u);

  write_dynamic_report(run, options, json_path);
  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_TRUE(doc["machine"].contains("cpu_model"));
  EXPECT_TRUE(doc["machine"].contains("isa_used"));
  EXPECT_EQ(doc["triangles"], 14);
  ASSERT_EQ(doc["frames"].size(), 4u);
  for (const nlohmann::json& f : doc["frames"]) {
    ASSERT_EQ(f["results"].size(), 16u);
    for (const nlohmann::json& r : f["results"]) {
      for (const char* key : {"size", "kind", "method", "rays", "triangles", "update_ms", "build_ms", "trace_ms",
                              "total_ms", "cold_ms", "cold_total_ms", "mismatches"}) {
        EXPECT_TRUE(r.contains(key)) << key;
      }
      EXPECT_DOUBLE_EQ(r["total_ms"].get<double>(),
                       r["update_ms"].get<double>() + r["build_ms"].get<double>() + r["trace_ms"].get<double>());
    }
  }
  EXPECT_EQ(doc["medians"].size(), 2u * 2u * 4u);
  // afra and ours against embree and embree-refit, per kind, warm and cold.
  ASSERT_EQ(doc["crossovers"].size(), 2u * 2u * 2u * 2u);
  for (const nlohmann::json& c : doc["crossovers"]) {
    EXPECT_FALSE(c["statement"].get<std::string>().empty());
    EXPECT_TRUE(c["dacrt"] == "afra" || c["dacrt"] == "ours");
    EXPECT_TRUE(c["embree"] == "embree" || c["embree"] == "embree-refit");
  }
}

TEST(DynamicBench, SkinnedFigureDacrtMethodsAgreeOnEveryFrame) {
  const std::string scene = testing::shared_scenes_dir() + "/animated/BrainStem/BrainStem.gltf";
  if (!std::ifstream(scene)) GTEST_SKIP() << scene << " is absent (../shared/scenes beside the clone)";
  const BenchOptions options =
      parse_bench_options({"--scene", scene, "--frames", "0-48:24", "--sizes", "48", "--repeat", "1"});
  std::ostringstream log;
  const DynamicRun run = run_dynamic_benchmark(options, log);
  EXPECT_EQ(run.triangles, 61666u);
  ASSERT_EQ(run.frames.size(), 3u);
  EXPECT_EQ(run.dacrt_disagreements, 0u) << log.str();
  // Embree's test is not watertight: on 61,666 small triangles a ray may slip through a shared edge now and then
  // (README, "DACRT on an animated scene"), which is Embree's answer to report, not this benchmark's to fail.
  // Most of the rays must still agree.
  for (const FrameMeasurement& f : run.frames) {
    for (const BenchResult& r : f.results) EXPECT_LE(r.mismatches + r.t_mismatches, r.rays / 1000) << r.method;
  }
}

TEST(DynamicBench, FramesPastTheAnimationAreRefusedByName) {
  TempDir dir;
  const std::string scene = write_animated_boxes(dir);
  std::ostringstream log;
  expect_invalid_argument(
      [&] { run_dynamic_benchmark(parse_bench_options({"--scene", scene, "--frames", "0-25", "--sizes", "8"}), log); },
      "--frames: frame 25 is at 1.042 s, past the end of animation 0 'slide'");
}

TEST(DynamicBench, AnAnimationTheFileLacksIsABadAnimationOption) {
  TempDir dir;
  const std::string scene = write_animated_boxes(dir);
  std::ostringstream log;
  expect_invalid_argument(
      [&] {
        run_dynamic_benchmark(parse_bench_options({"--scene", scene, "--frames", "0-2", "--animation", "walk"}), log);
      },
      "--animation: " + scene + ": no animation 'walk'");
}

}  // namespace
}  // namespace dacrt::bench
