#include "mismatch_report.h"

#include <cstdio>

namespace dacrt::bench {
namespace {

std::string hit_text(uint32_t prim, float t) {
  if (prim == HitStream::kNoHit) return "miss";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "#%u t=%.9g", prim, double(t));
  return buffer;
}

}  // namespace

void print_explanation(const MismatchExplanation& e, const std::string& reference, const std::string& other,
                       size_t examples, const std::string& indent, std::ostream& out) {
  out << indent << e.disagreements << " rays where " << other << " differs from " << reference
      << " (different triangle, or t beyond tolerance); " << e.sample.size() << " checked in double:";
  for (size_t c = 0; c < kDisagreementClasses; ++c) {
    out << " " << disagreement_class_name(DisagreementClass(c)) << " " << e.counts[c];
  }
  out << "\n";
  for (const auto& [key, count] : e.details) out << indent << "  " << count << " " << key << "\n";
  for (size_t c = 0; c < kDisagreementClasses; ++c) {
    size_t shown = 0;
    for (const ExplainedRay& r : e.sample) {
      if (size_t(r.verdict) != c || shown++ >= examples) continue;
      char buffer[160];
      if (r.truth.prim == HitStream::kNoHit) {
        std::snprintf(buffer, sizeof buffer, " oracle miss, origin offset %.3g", r.origin_offset);
      } else {
        std::snprintf(buffer, sizeof buffer, " oracle #%u t=%.9g, origin offset %.3g", r.truth.prim, r.truth.t,
                      r.origin_offset);
      }
      char exact[160];
      std::snprintf(exact, sizeof exact, " (in double t=%.9g, outside %.2g)", r.reference_oracle.t,
                    r.reference_oracle.outside);
      out << indent << "  e.g. ray " << r.ray << ": " << reference << " " << hit_text(r.reference_prim, r.reference_t)
          << (r.reference_prim == HitStream::kNoHit ? "" : exact);
      std::snprintf(exact, sizeof exact, " (in double t=%.9g, outside %.2g)", r.other_oracle.t, r.other_oracle.outside);
      out << ", " << other << " " << hit_text(r.other_prim, r.other_t)
          << (r.other_prim == HitStream::kNoHit ? "" : exact) << ";" << buffer << " -> "
          << disagreement_class_name(r.verdict) << " (" << r.detail << ")\n";
    }
  }
}

void write_explanation_csv(const MismatchExplanation& e, const RayStream& rays, const std::string& label, bool header,
                           std::ostream& out) {
  if (header) {
    out << "stream,ray,ox,oy,oz,dx,dy,dz,ref_prim,ref_t,ref_oracle_t,ref_outside,ref_margin,ref_cos,other_prim,"
           "other_t,other_oracle_t,other_outside,other_margin,other_cos,truth_prim,truth_t,origin_offset,origin_prim,class,"
           "detail\n";
  }
  const auto prim_text = [](uint32_t p) { return p == HitStream::kNoHit ? std::string("-1") : std::to_string(p); };
  for (const ExplainedRay& r : e.sample) {
    char buffer[512];
    const size_t i = r.ray;
    std::snprintf(buffer, sizeof buffer,
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g,%.17g,%.3g,%.3g,%.3g,%s,%.9g,%.17g,%.3g,%.3g,%.3g,%s,%.17g,%.3g",
                  double(rays.ox[i]), double(rays.oy[i]), double(rays.oz[i]), double(rays.dx[i]),
                  double(rays.dy[i]), double(rays.dz[i]), prim_text(r.reference_prim).c_str(),
                  double(r.reference_t), r.reference_oracle.t, r.reference_oracle.outside, r.reference_oracle.margin,
                  r.reference_oracle.cos_angle, prim_text(r.other_prim).c_str(), double(r.other_t),
                  r.other_oracle.t, r.other_oracle.outside, r.other_oracle.margin, r.other_oracle.cos_angle,
                  prim_text(r.truth.prim).c_str(), r.truth.t, r.origin_offset);
    out << label << "," << i << "," << buffer << "," << prim_text(r.origin_prim) << "," << disagreement_class_name(r.verdict) << ",\"" << r.detail
        << "\"\n";
  }
}

}  // namespace dacrt::bench
