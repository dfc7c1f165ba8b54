#include "mismatch_explainer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dacrt::bench {
namespace {

/// A self-hit is a hit closer to the origin than this many origin offsets (the offset moves the origin off the
/// plane by at most origin_offset_bound; a surface that close is the one the ray left, or its neighbour).
constexpr double kSelfHitOffsets = 4.0;

double direction_length(const RayStream& rays, size_t i) {
  return std::sqrt(double(rays.dx[i]) * rays.dx[i] + double(rays.dy[i]) * rays.dy[i] +
                   double(rays.dz[i]) * rays.dz[i]);
}

/// Planes this close to parallel count as coplanar where they meet the ray at the same distance.
constexpr double kCoplanarSine = 1e-6;
/// Double rounding: a crossing point this close outside a triangle (relative to the coordinate scale) is on
/// its edge in exact arithmetic.
constexpr double kExactRelative = 1e-12;

// The reasons a side is wrong (Side::error); the counts are grouped by them, so they carry no numbers.
const std::string kBehindStart = "hit a triangle behind its start";
const std::string kMissedCloser = "missed a closer triangle";
const std::string kNoHit = "no hit where the oracle finds one";

/// One side's answer as the oracle sees it: wrong (with the reason), fair (right within a float test's rounding
/// of an edge), or exactly right.
struct Side {
  uint32_t prim = HitStream::kNoHit;
  float t = 0;
  OracleTriangleHit h;
  std::string error;  // empty: fair or exact
  bool exact = false;
};

/// The closest hit no float test may miss: the oracle's closest, unless the ray meets it only within the edge
/// tolerance of an edge that no neighbour covers as the ray sees it (an open edge, a crack, a silhouette fold),
/// in which case the closest hit that is clearly inside a triangle. A float test traces a ray perturbed by its
/// roundings (the shear alone moves it by a few ulps of t), so near such an edge it may fairly pass or hit.
double required_t(const DoubleOracle& oracle, const OracleRay& ray, const RayStream& rays, size_t i,
                  const OracleClosest& truth, const HitTolerance& tolerance) {
  if (truth.prim == HitStream::kNoHit) return std::numeric_limits<double>::infinity();
  const double edge = edge_tolerance(tolerance, rays, i, truth.t);
  const OracleTriangleHit h = oracle.intersect(ray, truth.prim);
  if (h.margin > edge) return truth.t;
  const double dt = t_tolerance(tolerance, rays, i, truth.t, truth.t);
  const std::vector<uint32_t> near = oracle.candidates(ray, truth.t - dt, truth.t + dt, edge);
  if (oracle.edge_covered(ray, truth.prim, h.nearest_edge, near)) return truth.t;  // a shared, unfolded edge
  const OracleClosest clear =
      oracle.closest_clear(ray, [&](double t) { return edge_tolerance(tolerance, rays, i, t); });
  return clear.prim == HitStream::kNoHit ? std::numeric_limits<double>::infinity() : clear.t;
}

Side judge_side(const DoubleOracle& oracle, const OracleRay& ray, const RayStream& rays, size_t i, uint32_t prim,
                float t, const OracleClosest& truth, double t_required, const HitTolerance& tolerance) {
  Side s{prim, t, {}, {}, false};
  if (prim == HitStream::kNoHit) {
    if (std::isfinite(t_required)) s.error = kNoHit;
    s.exact = truth.prim == HitStream::kNoHit;
    return s;
  }
  s.h = oracle.intersect(ray, prim);
  const double dt = t_tolerance(tolerance, rays, i, s.h.t, t);
  if (s.h.degenerate) {
    s.error = "hit a degenerate triangle";
  } else if (s.h.parallel) {
    s.error = "hit a triangle parallel to the ray";
  } else if (s.h.t < ray.tmin) {
    // Behind the start even by a hair: the origin offset exists to make this unambiguous.
    s.error = kBehindStart;
  } else if (s.h.outside > edge_tolerance(tolerance, rays, i, s.h.t)) {
    s.error = "hit a triangle the ray passes outside";
  } else if (std::fabs(s.h.t - double(t)) > dt) {
    s.error = "t off the exact distance beyond tolerance";
  } else if (s.h.t > t_required + t_tolerance(tolerance, rays, i, s.h.t, t_required)) {
    s.error = kMissedCloser;
  }
  const double scale = coordinate_scale(rays, i, s.h.t);
  s.exact = s.error.empty() && s.h.outside <= kExactRelative * scale &&
            (truth.prim == HitStream::kNoHit || s.h.t <= truth.t + dt);
  return s;
}

/// How a hit near the origin relates to the triangle the ray starts from.
std::string origin_relation(const DoubleOracle& oracle, uint32_t prim, uint32_t origin_prim) {
  if (origin_prim == HitStream::kNoHit || prim == HitStream::kNoHit) return "";
  if (prim == origin_prim) return ", the triangle it starts from";
  if (oracle.plane_sine(prim, origin_prim) <= kCoplanarSine) return ", coplanar with the one it starts from";
  return ", not coplanar with the one it starts from";
}

ExplainedRay classify(const DoubleOracle& oracle, const RayStream& rays, size_t i, const HitStream& reference,
                      const HitStream& other, uint32_t origin_prim, const HitTolerance& tolerance) {
  ExplainedRay e;
  e.ray = i;
  e.origin_prim = origin_prim;
  e.reference_prim = reference.prim[i], e.other_prim = other.prim[i];
  e.reference_t = reference.t[i], e.other_t = other.t[i];
  e.origin_offset = origin_offset_bound(rays, i);
  const OracleRay ray = oracle_ray(rays, i);
  e.truth = oracle.closest(ray);
  const double t_required = required_t(oracle, ray, rays, i, e.truth, tolerance);
  const Side ref = judge_side(oracle, ray, rays, i, e.reference_prim, e.reference_t, e.truth, t_required, tolerance);
  const Side oth = judge_side(oracle, ray, rays, i, e.other_prim, e.other_t, e.truth, t_required, tolerance);
  e.reference_oracle = ref.h, e.other_oracle = oth.h;
  const auto side_name = [](bool reference_side) { return std::string(reference_side ? "reference" : "other"); };

  if (ref.error.empty() && oth.error.empty()) {
    const bool both_hit = ref.prim != HitStream::kNoHit && oth.prim != HitStream::kNoHit;
    const bool same_distance =
        both_hit && std::fabs(ref.h.t - oth.h.t) <= t_tolerance(tolerance, rays, i, ref.h.t, oth.h.t);
    if (same_distance) {
      e.verdict = DisagreementClass::tie;
      if (ref.prim == oth.prim) {
        e.detail = "same triangle";
      } else if (oracle.plane_sine(ref.prim, oth.prim) <= kCoplanarSine) {
        e.detail = "coplanar triangles";
      } else if (!ref.exact || !oth.exact || ref.h.margin <= edge_tolerance(tolerance, rays, i, ref.h.t) ||
                 oth.h.margin <= edge_tolerance(tolerance, rays, i, oth.h.t)) {
        e.detail = "shared edge or vertex";
      } else {
        e.detail = "surfaces crossing";
      }
      return e;
    }
    // Both defensible, at different distances: one side takes (or skips) a triangle that the ray meets or misses
    // by less than a float test's rounding of its edge, where no neighbour lies across that edge.
    e.verdict = DisagreementClass::edge_graze;
    const bool reference_exact = ref.exact && !oth.exact;
    e.detail = !ref.exact && !oth.exact ? "neither exact"
                                        : side_name(reference_exact) + " exact, " + side_name(!reference_exact) +
                                              " within float error of an open edge";
    return e;
  }
  // A wrong answer at the origin, or a right one there that the other side misses: a self-hit.
  const double length = direction_length(rays, i);
  const auto near_origin = [&](const Side& s) {
    return s.prim != HitStream::kNoHit &&
           std::min(std::fabs(s.h.t), std::fabs(double(s.t))) * length <= kSelfHitOffsets * e.origin_offset;
  };
  if (ref.error.empty() != oth.error.empty()) {
    const bool reference_wrong = !ref.error.empty();
    const Side& wrong = reference_wrong ? ref : oth;
    const Side& right = reference_wrong ? oth : ref;
    // Self-hits: a hit behind the offset origin is on the surface the ray leaves (or one through its start);
    // a real hit right at the origin that the other side skips is the same problem the other way round.
    if (wrong.error == kBehindStart) {
      e.verdict = DisagreementClass::self_hit;
      e.detail = side_name(reference_wrong) + " hits behind its start" +
                 origin_relation(oracle, wrong.prim, origin_prim);
      return e;
    }
    if (near_origin(right) && (wrong.error == kMissedCloser || wrong.error == kNoHit)) {
      e.verdict = DisagreementClass::self_hit;
      e.detail = side_name(reference_wrong) + " misses a surface at the origin" +
                 origin_relation(oracle, right.prim, origin_prim);
      return e;
    }
    e.verdict = reference_wrong ? DisagreementClass::reference_wrong : DisagreementClass::other_wrong;
    e.detail = wrong.error;
    if (wrong.error == kMissedCloser || wrong.error == kNoHit) {
      // Leaks: how deep inside its edges the missed hit lies (shallow: at a shared edge).
      // (When the oracle's closest lies at an open edge, the required hit is a clear one further on.)
      const bool shallow = t_required == e.truth.t && oracle.intersect(ray, e.truth.prim).margin <=
                                                          edge_tolerance(tolerance, rays, i, e.truth.t);
      e.detail += shallow ? " at a covered shared edge" : " well inside its edges";
    }
    return e;
  }
  e.verdict = DisagreementClass::unexplained;
  e.detail = "reference: " + ref.error + "; other: " + oth.error;
  return e;
}

}  // namespace

const char* disagreement_class_name(DisagreementClass c) {
  switch (c) {
    case DisagreementClass::tie: return "tie";
    case DisagreementClass::self_hit: return "self_hit";
    case DisagreementClass::reference_wrong: return "reference_wrong";
    case DisagreementClass::other_wrong: return "other_wrong";
    case DisagreementClass::edge_graze: return "edge_graze";
    case DisagreementClass::unexplained: return "unexplained";
  }
  return "?";
}

double origin_offset_bound(const RayStream& rays, size_t i) {
  // offset_ray_origin moves each component by at most 256 ulps of itself, or by 1/65536 within 1/32 of zero.
  double bound2 = 0;
  for (const float p : {rays.ox[i], rays.oy[i], rays.oz[i]}) {
    const double a = std::fabs(double(p));
    const double step = a < 1.0 / 32 ? 1.0 / 65536 : 256.0 * (std::nextafter(float(a), INFINITY) - float(a));
    bound2 += step * step;
  }
  return std::sqrt(bound2);
}

MismatchExplanation explain_mismatches(const DoubleOracle& oracle, const RayStream& rays, const HitStream& reference,
                                       const HitStream& other, const std::vector<uint32_t>* origin_triangles,
                                       size_t max_samples, const HitTolerance& tolerance) {
  MismatchExplanation out;
  std::vector<size_t> disagreeing;
  for (size_t i = 0; i < other.size(); ++i) {
    const HitVerdict v = judge_hit(rays, i, reference.prim[i], reference.t[i], other.prim[i], other.t[i], nullptr,
                                   tolerance);
    if (v == HitVerdict::t_mismatch || v == HitVerdict::mismatch) disagreeing.push_back(i);
  }
  out.disagreements = disagreeing.size();
  const size_t n = std::min(max_samples, disagreeing.size());
  out.sample.resize(n);
  // Evenly spaced over the disagreements, so that the sample represents the whole image, not its top rows.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const size_t i = disagreeing[k * disagreeing.size() / n];
      const uint32_t origin_prim = origin_triangles ? (*origin_triangles)[i] : HitStream::kNoHit;
      out.sample[k] = classify(oracle, rays, i, reference, other, origin_prim, tolerance);
    }
  });
  for (const ExplainedRay& e : out.sample) {
    ++out.counts[size_t(e.verdict)];
    const std::string key = std::string(disagreement_class_name(e.verdict)) + ": " + e.detail;
    auto it = std::find_if(out.details.begin(), out.details.end(), [&](const auto& d) { return d.first == key; });
    if (it == out.details.end()) {
      out.details.emplace_back(key, 1);
    } else {
      ++it->second;
    }
  }
  return out;
}

}  // namespace dacrt::bench
