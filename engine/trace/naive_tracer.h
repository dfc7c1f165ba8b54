#pragma once
// Brute force, for tests only: every ray against every triangle with the same watertight kernel the DACRT leaves
// use. It is the oracle that DACRT must match exactly: same triangle, same t, for every ray.

#include <string>
#include <vector>

#include "dacrt/prepared_rays.h"
#include "dacrt/triangle_soup.h"
#include "trace/tracer.h"

namespace dacrt {

class NaiveTracer final : public Tracer {
 public:
  explicit NaiveTracer(const TracerOptions& options);
  std::string_view name() const override { return "naive"; }
  void set_scene(const TriangleMesh& mesh) override;
  double build_ms() const override { return build_ms_; }
  TraceStats trace_closest(const RayStream& rays, HitStream& hits) override;
  TraceStats trace_any(const RayStream& rays, OcclusionStream& occluded) override;

 private:
  TraceStats trace(const RayStream& rays, bool any_hit);
  TracerOptions options_;
  const struct KernelTable& kernels_;
  TriangleSoup soup_;

  double build_ms_ = 0;
  PreparedRays prepared_;
};

}  // namespace dacrt
