#include "rays/ray_stream.h"

#include <cmath>
#include <sstream>

namespace dacrt {

void RayStream::clear() { resize(0); }

void RayStream::reserve(size_t n) {
  for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &tmin, &tmax}) v->reserve(n);
}

void RayStream::resize(size_t n) {
  for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &tmin, &tmax}) v->resize(n);
}

void RayStream::push_back(const Vec3f& origin, const Vec3f& direction, float t_min, float t_max) {
  ox.push_back(origin.x); oy.push_back(origin.y); oz.push_back(origin.z);
  dx.push_back(direction.x); dy.push_back(direction.y); dz.push_back(direction.z);
  tmin.push_back(t_min); tmax.push_back(t_max);
}

void RayStream::set(size_t i, const Vec3f& origin, const Vec3f& direction, float t_min, float t_max) {
  ox[i] = origin.x; oy[i] = origin.y; oz[i] = origin.z;
  dx[i] = direction.x; dy[i] = direction.y; dz[i] = direction.z;
  tmin[i] = t_min; tmax[i] = t_max;
}

void validate_rays(const RayStream& rays) {
  const size_t n = rays.size();
  for (const auto* v : {&rays.oy, &rays.oz, &rays.dx, &rays.dy, &rays.dz, &rays.tmin, &rays.tmax}) {
    if (v->size() != n) throw RayError("ray stream components have different lengths");
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec3f o = rays.origin(i), d = rays.direction(i);
    const char* what = nullptr;
    if (!is_finite(o)) what = "a non-finite origin";
    else if (!is_finite(d)) what = "a non-finite direction";
    else if (d.x == 0.f && d.y == 0.f && d.z == 0.f) what = "a zero direction";
    else if (std::isnan(rays.tmin[i]) || std::isnan(rays.tmax[i])) what = "a NaN tmin or tmax";
    else if (!(rays.tmin[i] >= 0.f) || std::isinf(rays.tmin[i])) what = "tmin that is negative or infinite";
    else if (rays.tmax[i] < rays.tmin[i]) what = "tmax < tmin";
    if (what) {
      std::ostringstream msg;
      msg << "ray " << i << " has " << what << " (origin " << o.x << ", " << o.y << ", " << o.z << "; direction "
          << d.x << ", " << d.y << ", " << d.z << "; tmin " << rays.tmin[i] << ", tmax " << rays.tmax[i] << ")";
      throw RayError(msg.str());
    }
  }
}

}  // namespace dacrt
