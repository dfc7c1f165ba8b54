// Partial renders (RenderSettings::sample_begin / sample_count): a range of the job's samples traces exactly
// those paths of the full job, so ranges [0, a) + [a, spp) merged (output/render_merge.h) give the image of all
// spp: alpha bit for bit, colour and AOVs within 2^-23 relative (each part's mean is rounded to float once),
// and their statistics add up to the full render's ray counts.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>
#include <string>
#include <vector>

#include "output/render_merge.h"
#include "output/render_output.h"
#include "output/statistics_merge.h"
#include "render/render_statistics_json.h"
#include "render/render_test_support.h"
#include "render/renderer.h"
#include "scene/builtin_scenes.h"

#include <nlohmann/json.hpp>

namespace dacrt {
namespace {

using namespace render_testing;

RenderSettings job() {
  RenderSettings s = small_settings(24, 7, 4);
  s.aovs = true;
  s.environment = {0.3f, 0.4f, 0.5f};
  return s;
}

RenderSettings part(int begin, int count) {
  RenderSettings s = job();
  s.sample_begin = begin;
  s.sample_count = count;
  return s;
}

/// Every channel within 2^-23 relative of the full render's (or 1e-6 absolute near zero, for the signed
/// normals); alpha exactly.
void expect_merge_matches(const ImageRGBA& merged, const ImageRGBA& full, const char* what, bool exact_alpha) {
  ASSERT_EQ(merged.width, full.width);
  size_t identical = 0;
  for (size_t i = 0; i < full.pixels.size(); ++i) {
    const float a = merged.pixels[i], b = full.pixels[i];
    if (std::isinf(b)) {
      ASSERT_EQ(a, b) << what << " value " << i;
      ++identical;
      continue;
    }
    if (i % 4 == 3 && exact_alpha) {
      ASSERT_EQ(a, b) << what << " alpha of pixel " << i / 4;
    }
    ASSERT_NEAR(a, b, std::max(1e-6f, 2.4e-7f * std::fabs(b))) << what << " value " << i;
    identical += a == b;
  }
  EXPECT_GT(double(identical), 0.5 * double(full.pixels.size())) << what << ": most values bit-identical";
}

TEST(RendererSampleRange, TwoRangesMergeIntoTheFullRender) {
  const RenderScene scene = kitchen_sink_scene(make_cornell_box());
  const RenderResult full = render(scene, job());
  TempFolder dir;
  std::vector<std::string> files;
  std::vector<std::pair<std::string, std::string>> reports;
  for (const auto& [begin, count] : std::vector<std::pair<int, int>>{{3, 4}, {0, 3}}) {  // out of order on purpose
    const RenderSettings s = part(begin, count);
    const RenderResult r = render(scene, s);
    files.push_back(dir.file("part" + std::to_string(begin) + ".exr"));
    output::write_render_exr(files.back(), r, output::render_metadata(s, scene.source, "sha256:test", 0.5));
    reports.emplace_back(files.back(), render_report_json(scene, s, r));
  }
  const output::MergedRender merged = output::merge_render_parts(files);
  expect_merge_matches(merged.images.color, full.color, "colour", true);
  expect_merge_matches(merged.images.albedo, full.albedo, "albedo", true);
  expect_merge_matches(merged.images.normal, full.normal, "normal", true);
  expect_merge_matches(merged.images.depth, full.depth, "depth", true);

  // The statistics: ray counts per bounce and in all are the full render's (the same paths), times add up.
  const nlohmann::json whole = nlohmann::json::parse(render_report_json(scene, job(), full));
  const nlohmann::json sum = nlohmann::json::parse(output::merge_statistics_reports(reports));
  EXPECT_EQ(sum["job"]["sample_begin"], 0);
  EXPECT_EQ(sum["job"]["sample_count"], 7);
  ASSERT_EQ(sum["bounces"].size(), whole["bounces"].size());
  for (size_t b = 0; b < whole["bounces"].size(); ++b) {
    for (const char* key : {"primary_rays", "secondary_rays", "shadow_rays", "refraction_rays", "continuation_rays"}) {
      EXPECT_EQ(sum["bounces"][b][key], whole["bounces"][b][key]) << "bounce " << b << " " << key;
    }
    EXPECT_EQ(sum["bounces"][b]["bounce"], b);
  }
  EXPECT_EQ(sum["totals"]["rays"], whole["totals"]["rays"]);
  double part_ms = 0;
  for (const auto& [file, text] : reports) part_ms += nlohmann::json::parse(text)["totals"]["total_ms"].get<double>();
  EXPECT_DOUBLE_EQ(sum["totals"]["total_ms"].get<double>(), part_ms);
  EXPECT_EQ(sum["parts"].size(), 2u);
  EXPECT_EQ(sum["parts"][0]["sample_begin"], 0) << "the parts are listed in sample order";
}

TEST(RendererSampleRange, ARangeIsTheMeanOfItsOwnSamples) {
  // One sample at a time: the mean of the seven one-sample parts is the full render.
  const RenderScene scene = make_cornell_box();
  const RenderResult full = render(scene, job());
  std::vector<double> sum(full.color.pixels.size(), 0.0);
  for (int k = 0; k < 7; ++k) {
    const RenderResult r = render(scene, part(k, 1));
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += r.color.pixels[i];
  }
  for (size_t i = 0; i < sum.size(); ++i) {
    ASSERT_NEAR(float(sum[i] / 7.0), full.color.pixels[i], std::max(1e-6f, 4e-7f * std::fabs(full.color.pixels[i])));
  }
  // A part differs from the full render: it is its own samples, not a copy.
  EXPECT_FALSE(bit_identical(render(scene, part(0, 3)).color, full.color));
  // sample_count 0 means "to spp".
  EXPECT_TRUE(bit_identical(render(scene, part(2, 0)).color, render(scene, part(2, 5)).color));
}

TEST(RendererSampleRange, RangesOutsideTheJobAreRefusedNamingTheField) {
  const RenderScene scene = make_cornell_box();
  for (const auto& [begin, count, field] : std::vector<std::tuple<int, int, std::string>>{
           {7, 0, "sample_begin"}, {-1, 0, "sample_begin"}, {3, 5, "sample_count"}, {0, -2, "sample_count"}}) {
    try {
      render(scene, part(begin, count));
      ADD_FAILURE() << begin << " + " << count << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace dacrt
