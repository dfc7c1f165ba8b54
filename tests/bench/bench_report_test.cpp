// dacrt-bench end to end, in process: scenes with the same file name get names of their own in the results and
// the JSON, each file result carries its path as scene_file (null for a procedural scene), and every compared
// ray is counted in exactly one of the comparison classes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench_runner.h"
#include "report_json.h"
#include "scene/scene_test_support.h"

namespace dacrt::bench {
namespace {

std::string write_quad(const dacrt::scene_testing::TempDir& dir, const std::string& name, float z) {
  std::filesystem::create_directories(std::filesystem::path(dir.file(name)).parent_path());
  dacrt::scene_testing::GltfWriter w;
  const std::vector<Vec3f> quad{{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
  const std::vector<uint16_t> indices{0, 1, 2, 0, 2, 3};
  w.add_node({{"mesh", w.add_mesh(w.add_positions(quad), w.add_indices(indices))}});
  w.set_scene({0});
  return name.ends_with(".glb") ? w.write_glb(dir, name) : w.write_embedded(dir, name);
}

TEST(BenchReport, EveryScenesNameIsUniqueAndFilesCarryTheirPath) {
  dacrt::scene_testing::TempDir dir;
  BenchOptions options;
  options.scenes = {write_quad(dir, "a/scene.gltf", 0), write_quad(dir, "b/scene.gltf", 1),
                    write_quad(dir, "m/foo.glb", 2), write_quad(dir, "m/foo.gltf", 3), "hall"};
  options.sizes = {8};
  options.spp = 1;
  options.kinds = {"primary", "secondary"};
  options.methods = {"afra", "embree"};
  options.explain_mismatches = 10;
  std::ostringstream log;
  const BenchRun run = run_benchmark(options, log);
  ASSERT_EQ(run.results.size(), 5u * 2u * 2u) << log.str();
  EXPECT_EQ(run.dacrt_disagreements, 0u);
  const std::vector<std::string> expected{"a", "b", "foo.glb", "foo.gltf", "hall"};
  for (size_t i = 0; i < run.results.size(); ++i) {
    const BenchResult& r = run.results[i];
    EXPECT_EQ(r.scene, expected[i / 4]);
    if (r.scene == "hall") {
      EXPECT_FALSE(r.scene_file.has_value());
    } else {
      ASSERT_TRUE(r.scene_file.has_value());
      EXPECT_EQ(*r.scene_file, options.scenes[i / 4]);
    }
    if (r.method == "embree") {
      EXPECT_EQ(r.identical + r.t_ulp_differences + r.t_mismatches + r.ties + r.mismatches, r.rays) << r.scene;
    }
  }

  const std::string json_path = dir.file("out.json");
  write_json_report(run.results, options, json_path);
  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["results"].size(), run.results.size());
  for (const nlohmann::json& r : doc["results"]) {
    ASSERT_TRUE(r.contains("scene_file"));
    for (const char* key : {"identical", "t_ulp_differences", "t_mismatches", "ties", "mismatches"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
    // --explain-mismatches: the oracle's counts for every compared result, none for the reference.
    EXPECT_EQ(r.contains("explained"), r["method"] == "embree");
    if (r["scene"] == "hall") {
      EXPECT_TRUE(r["scene_file"].is_null());
    } else {
      EXPECT_TRUE(r["scene_file"].is_string());
    }
  }
  EXPECT_EQ(doc["results"][0]["scene"], "a");
  EXPECT_EQ(doc["results"][4]["scene"], "b");
}

}  // namespace
}  // namespace dacrt::bench
