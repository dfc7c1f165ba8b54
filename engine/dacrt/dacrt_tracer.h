#pragma once
// The Tracer for both DACRT methods: `afra` (Áfra 2012) and `ours` (Nabata et al. 2013) are the same class with
// different DacrtConfig mechanism switches (see node_split.h for the only code where they part).

#include <string>
#include <vector>

#include "dacrt/kernels/kernel_table.h"
#include "dacrt/prepared_rays.h"
#include "dacrt/triangle_soup.h"
#include "trace/tracer.h"

namespace dacrt {

class DacrtTracer final : public Tracer {
 public:
  /// Throws std::invalid_argument for an invalid config or an ISA the CPU lacks.
  DacrtTracer(std::string name, const TracerOptions& options);

  std::string_view name() const override { return name_; }
  void set_scene(const TriangleMesh& mesh) override;
  double build_ms() const override { return build_ms_; }
  TraceStats trace_closest(const RayStream& rays, HitStream& hits) override;
  TraceStats trace_any(const RayStream& rays, OcclusionStream& occluded) override;

  const DacrtConfig& config() const { return options_.dacrt; }

 private:
  /// Prepares the records and runs the recursion; the caller writes the results back.
  TraceStats trace(const RayStream& rays, bool any_hit);

  std::string name_;
  TracerOptions options_;
  const KernelTable& kernels_;
  TriangleSoup soup_;
  double build_ms_ = 0;
  PreparedRays prepared_;
  std::vector<uint64_t> inside_bits_;
};

}  // namespace dacrt
