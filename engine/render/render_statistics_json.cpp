#include "render/render_statistics_json.h"

#include <cmath>
#include <memory>

#include <nlohmann/json.hpp>

#include "dacrt/dacrt_tracer.h"
#include "trace/tracer.h"

namespace dacrt {
namespace {

// ordered_json keeps the fields in the order the README documents them.
using Json = nlohmann::ordered_json;

/// JSON has no NaN or infinity; nlohmann would write null anyway, but saying so here keeps the schema explicit.
Json finite_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

const char* sampling_name(RaySampling sampling) {
  switch (sampling) {
    case RaySampling::strided: return "strided";
    case RaySampling::random: return "random";
    case RaySampling::first: return "first";
  }
  return "unknown";
}

Json dacrt_json(const DacrtConfig& c) {
  return Json{
      {"bin_count", c.bin_count},
      {"leaf_max_rays", c.leaf_max_rays},
      {"leaf_max_triangles", c.leaf_max_triangles},
      {"traversal_cost", c.traversal_cost},
      {"intersection_cost", c.intersection_cost},
      {"ray_sampled_split_cost", c.ray_sampled_split_cost},
      {"sampled_traversal_order", c.sampled_traversal_order},
      {"skip_filtering", c.skip_filtering},
      {"sample_count", c.sample_count},
      {"sampling_min_rays", c.sampling_min_rays},
      {"sampling_expected_saving", c.sampling_expected_saving},
      {"sampled_split_confidence", c.sampled_split_confidence},
      {"skip_alpha_threshold", c.skip_alpha_threshold},
      {"box_test_cost", c.box_test_cost},
      {"triangle_test_cost", c.triangle_test_cost},
      {"sampling", sampling_name(c.sampling)},
      {"double_miss_counts_right", c.double_miss_counts_right},
      {"order_from_rays_meeting_both", c.order_from_rays_meeting_both},
      {"one_pass_filter", c.one_pass_filter},
      {"child_placement", c.child_placement == ChildPlacement::front            ? "front"
                          : c.child_placement == ChildPlacement::second_at_back ? "second_at_back"
                                                                                : "fewer_swaps"},
      {"median_split_depth", c.median_split_depth},
  };
}

Json vec3_json(const Vec3f& v) { return Json::array({v.x, v.y, v.z}); }

Json job_json(const RenderSettings& s) {
  Json pose = nullptr;  // null: the camera came from `camera` (an index, or -1 for the default)
  if (s.camera_pose) {
    pose = Json{{"eye", vec3_json(s.camera_pose->eye)},
                {"target", vec3_json(s.camera_pose->target)},
                {"up", vec3_json(s.camera_pose->up)},
                {"vertical_fov_degrees", s.camera_pose->vertical_fov_degrees}};
  }
  return Json{
      {"width", s.width},
      {"height", s.height},
      {"spp", s.spp},
      {"sample_begin", s.sample_begin},
      {"sample_count", s.samples_taken()},
      {"bounces", s.bounces},
      {"method", s.method},
      {"seed", s.seed},
      {"threads", s.threads},
      {"camera", s.camera},
      {"camera_pose", pose},
      {"environment", vec3_json(s.environment)},
      {"environment_map", s.environment_map},
      {"environment_auto", s.environment_auto},
      {"aovs", s.aovs},
      {"force_all_effects", s.force_all_effects},
      {"max_paths_per_wave", s.max_paths_per_wave},
  };
}

Json scene_json(const RenderScene& scene, const RenderStatistics& stats) {
  uint64_t emissive_triangles = 0;
  for (size_t t = 0; t < scene.triangle_material.size(); ++t) {
    if (scene.triangle_material[t] < scene.materials.size() && scene.material_of(t).is_emissive()) {
      ++emissive_triangles;
    }
  }
  Json effects = Json::array();
  for (const EffectDecision& e : stats.effects) {
    effects.push_back(Json{{"name", e.name}, {"enabled", e.enabled}, {"reason", e.reason}});
  }
  return Json{
      {"name", scene.name},
      {"source", scene.source},
      {"triangles", scene.mesh.triangle_count()},
      {"vertices", scene.mesh.positions.size()},
      {"materials", scene.materials.size()},
      {"lights", scene.lights.size()},
      {"emissive_triangles", emissive_triangles},
      {"textures", scene.textures.size()},
      {"cameras", scene.cameras.size()},
      {"warnings", scene.warnings},
      {"effects", effects},
  };
}

/// Every counter of one trace call (or of a sum of them).
Json trace_counters_json(const TraceStats& t) {
  return Json{
      {"rays", t.rays},
      {"ray_box_tests", t.ray_box_tests},
      {"sample_box_tests", t.sample_box_tests},
      {"ray_triangle_tests", t.ray_triangle_tests},
      {"nodes", t.nodes},
      {"leaves", t.leaves},
      {"skipped_filterings", t.skipped_filterings},
      {"sampled_nodes", t.sampled_nodes},
      {"sampled_rays", t.sampled_rays},
      {"median_fallbacks", t.median_fallbacks},
      {"max_depth", t.max_depth},
      {"trace_ms", t.trace_ms},
  };
}

/// Sums per-bounce counters and trace times (TraceStats::merge_counters leaves the times to the caller).
void accumulate(TraceStats& sum, const TraceStats& add) {
  sum.merge_counters(add);
  sum.trace_ms += add.trace_ms;
}

Json bounce_json(const BounceStatistics& b) {
  return Json{
      {"bounce", b.bounce},
      {"primary_rays", b.primary_rays},
      {"secondary_rays", b.secondary_rays},
      {"shadow_rays", b.shadow_rays},
      {"refraction_rays", b.refraction_rays},
      {"continuation_rays", b.continuation_rays},
      {"rays", b.primary_rays + b.secondary_rays + b.shadow_rays},
      {"trace_ms", b.trace_ms},
      {"shade_ms", b.shade_ms},
      {"ray_box_tests", b.closest.ray_box_tests + b.shadow.ray_box_tests},
      {"ray_triangle_tests", b.closest.ray_triangle_tests + b.shadow.ray_triangle_tests},
      {"nodes", b.closest.nodes + b.shadow.nodes},
      {"skipped_filterings", b.closest.skipped_filterings + b.shadow.skipped_filterings},
      {"closest", trace_counters_json(b.closest)},
      {"shadow", trace_counters_json(b.shadow)},
  };
}

Json totals_json(const RenderStatistics& s) {
  uint64_t primary = 0, secondary = 0, shadow_rays = 0, refraction = 0, continuation = 0;
  TraceStats closest, shadow;
  for (const BounceStatistics& b : s.bounces) {
    primary += b.primary_rays;
    secondary += b.secondary_rays;
    shadow_rays += b.shadow_rays;
    refraction += b.refraction_rays;
    continuation += b.continuation_rays;
    accumulate(closest, b.closest);
    accumulate(shadow, b.shadow);
  }
  return Json{
      {"primary_rays", primary},
      {"secondary_rays", secondary},
      {"shadow_rays", shadow_rays},
      {"refraction_rays", refraction},
      {"continuation_rays", continuation},
      {"rays", s.rays},
      {"ray_box_tests", closest.ray_box_tests + shadow.ray_box_tests},
      {"ray_triangle_tests", closest.ray_triangle_tests + shadow.ray_triangle_tests},
      {"nodes", closest.nodes + shadow.nodes},
      {"skipped_filterings", closest.skipped_filterings + shadow.skipped_filterings},
      {"closest", trace_counters_json(closest)},
      {"shadow", trace_counters_json(shadow)},
      {"total_ms", s.total_ms},
      {"trace_ms", s.trace_ms},
      {"shade_ms", s.shade_ms},
      {"build_ms", s.build_ms},
      {"rays_per_second", finite_or_null(s.rays_per_second)},
      {"peak_rss_bytes", s.peak_rss_bytes},
      {"nonfinite_pixels", s.nonfinite_pixels},
      {"nonfinite_contributions", s.nonfinite_contributions},
      {"max_path_depth", s.max_depth},
      {"waves", s.waves},
  };
}

}  // namespace

std::optional<DacrtConfig> effective_dacrt_config(const RenderSettings& settings) {
  if (settings.method != "afra" && settings.method != "ours") return std::nullopt;
  // Ask the factory rather than repeating its rule for the mechanism switches, so the report cannot drift from
  // what the tracer runs with. Constructing a DacrtTracer only validates the config; nothing is built.
  TracerOptions options;
  options.dacrt = settings.dacrt;
  const std::unique_ptr<Tracer> tracer = make_tracer(settings.method, options);
  if (const auto* dacrt_tracer = dynamic_cast<const DacrtTracer*>(tracer.get())) return dacrt_tracer->config();
  return std::nullopt;
}

std::string render_report_json(const RenderScene& scene, const RenderSettings& settings, const RenderResult& result,
                               const std::optional<ImageDifference>& vs_reference) {
  const RenderStatistics& stats = result.statistics;
  Json report{
      {"format", "dacrt-render-statistics"},
      {"schema_version", kRenderReportSchemaVersion},
      {"dacrt_version", DACRT_VERSION},
      {"job", job_json(settings)},
  };
  const std::optional<DacrtConfig> dacrt = effective_dacrt_config(settings);
  report["dacrt"] = dacrt ? dacrt_json(*dacrt) : Json(nullptr);
  report["scene"] = scene_json(scene, stats);
  report["bounces"] = Json::array();
  for (const BounceStatistics& b : stats.bounces) report["bounces"].push_back(bounce_json(b));
  report["totals"] = totals_json(stats);
  report["lit_by_auto_environment"] = stats.lit_by_auto_environment;
  report["warnings"] = stats.warnings;
  if (vs_reference) {
    report["reference"] = Json{
        {"rmse", finite_or_null(vs_reference->rmse)},
        {"relative_mse", finite_or_null(vs_reference->relative_mse)},
        {"psnr_db", finite_or_null(vs_reference->psnr_db)},
    };
  }
  return report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace dacrt
