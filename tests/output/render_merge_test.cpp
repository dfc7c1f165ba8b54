// output/render_merge.h and output/statistics_merge.h refusing what is not one job: overlapping and missing
// sample ranges, parts of different jobs (each attribute named), files that are not partial renders.

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "output/render_merge.h"
#include "output/render_output.h"
#include "output/statistics_merge.h"
#include "render/render_statistics_json.h"
#include "render/render_test_support.h"
#include "render/renderer.h"
#include "scene/builtin_scenes.h"

namespace dacrt::output {
namespace {

using namespace render_testing;

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const MergeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no MergeError";
  return "";
}

TEST(SampleRanges, TileTheJobOrNameTheGapOrTheOverlap) {
  EXPECT_EQ(order_sample_ranges({{"b", 4, 4}, {"a", 0, 4}}, 8), (std::vector<size_t>{1, 0}));
  EXPECT_EQ(refusal([] { order_sample_ranges({{"a", 0, 4}, {"b", 3, 5}}, 8); }),
            "a (samples [0, 4)) and b (samples [3, 8)) overlap");
  EXPECT_EQ(refusal([] { order_sample_ranges({{"a", 0, 2}, {"b", 4, 4}}, 8); }),
            "samples [2, 4) of 8 are in no part (the next part, b, starts at 4)");
  EXPECT_EQ(refusal([] { order_sample_ranges({{"b", 2, 6}}, 8); }),
            "samples [0, 2) of 8 are in no part (the next part, b, starts at 2)");
  EXPECT_EQ(refusal([] { order_sample_ranges({{"a", 0, 6}}, 8); }),
            "samples [6, 8) of 8 are in no part (the last part, a, ends at 6)");
  EXPECT_EQ(refusal([] { order_sample_ranges({}, 8); }), "no parts to merge");
}

class RenderMergeRefusal : public ::testing::Test {
 protected:
  /// Writes the part [begin, begin + count) of the job `s` (whose range fields are overwritten).
  std::string write_part(const std::string& name, RenderSettings s, int begin, int count,
                         const std::string& scene_hash = "sha256:one") {
    s.sample_begin = begin;
    s.sample_count = count;
    const RenderResult r = render(scene_, s);
    const std::string path = dir_.file(name);
    write_render_exr(path, r, render_metadata(s, scene_.source, scene_hash, 0.1));
    reports_[path] = render_report_json(scene_, s, r);
    return path;
  }
  RenderScene scene_ = make_cornell_box();
  RenderSettings job_ = small_settings(8, 4, 2);
  TempFolder dir_;
  std::map<std::string, std::string> reports_;
};

TEST_F(RenderMergeRefusal, PartsOfDifferentJobsNameTheAttribute) {
  const std::string a = write_part("a.exr", job_, 0, 2);
  RenderSettings other = job_;
  other.seed = 99;
  EXPECT_EQ(refusal([&] { merge_render_parts({a, write_part("seed.exr", other, 2, 2)}); }),
            a + " and " + dir_.file("seed.exr") + " are parts of different jobs: dacrt/seed is 7 in " + a + ", 99 in " +
                dir_.file("seed.exr"));
  other = job_;
  other.bounces = 3;
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("b.exr", other, 2, 2)}); }).find("dacrt/bounces is 2"),
            std::string::npos);
  other = job_;
  other.method = "afra";
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("m.exr", other, 2, 2)}); }).find("dacrt/method is ours"),
            std::string::npos);
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("h.exr", job_, 2, 2, "sha256:two")}); })
                .find("dacrt/sceneHash is sha256:one"),
            std::string::npos);
  other = job_;
  other.width = 9;
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("w.exr", other, 2, 2)}); }).find("the size is 8x8"),
            std::string::npos);
  other = job_;
  other.environment = {1.f, 1.f, 1.f};
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("e.exr", other, 2, 2)}); }).find("dacrt/jobHash"),
            std::string::npos);
  other = job_;
  other.aovs = true;
  EXPECT_NE(refusal([&] { merge_render_parts({a, write_part("v.exr", other, 2, 2)}); }).find("the channel list"),
            std::string::npos);
  // The same refusals for the statistics, by the job's field.
  const std::string s = dir_.file("seed.exr");
  EXPECT_NE(refusal([&] { merge_statistics_reports({{a, reports_[a]}, {s, reports_[s]}}); }).find("job.seed is 7"),
            std::string::npos);
}

TEST_F(RenderMergeRefusal, OverlapsGapsAndForeignFilesAreRefused) {
  const std::string a = write_part("a.exr", job_, 0, 3);
  const std::string b = write_part("b.exr", job_, 2, 2);
  EXPECT_NE(refusal([&] { merge_render_parts({a, b}); }).find("overlap"), std::string::npos);
  EXPECT_NE(refusal([&] { merge_statistics_reports({{a, reports_[a]}, {b, reports_[b]}}); }).find("overlap"),
            std::string::npos);
  EXPECT_NE(refusal([&] { merge_render_parts({a}); }).find("samples [3, 4) of 4 are in no part"), std::string::npos);
  // An EXR without the range attributes: not a dacrt-render part.
  const std::string plain = dir_.file("plain.exr");
  write_exr(plain, ImageRGBA(8, 8), {}, {});
  EXPECT_EQ(refusal([&] { merge_render_parts({plain}); }),
            plain + ": no dacrt/spp attribute (not a dacrt-render image, or one written before sample ranges)");
  EXPECT_NE(refusal([&] { merge_statistics_reports({{"x.json", "{\"format\": \"other\"}"}}); })
                .find("x.json: not a dacrt-render statistics report"),
            std::string::npos);
}

TEST_F(RenderMergeRefusal, AWholeRenderMergesWithNothingElseIntoItself) {
  const std::string whole = write_part("whole.exr", job_, 0, 0);
  const MergedRender merged = merge_render_parts({whole});
  EXPECT_TRUE(bit_identical(merged.images.color, read_image(whole)));
}

}  // namespace
}  // namespace dacrt::output
