#include "query/triangle_distance.h"

#include <algorithm>
#include <cmath>

namespace clearance {

namespace {

// Does segment p0-p1 cross triangle abc (closed)? Signed volumes, exact up to rounding;
// near-misses are caught anyway by the segment and vertex distances, which are ~0 there.
bool segment_crosses_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double d0 = dot(n, p0 - a), d1 = dot(n, p1 - a);
  if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0) || d0 == d1) return false;
  const Vec3 x = p0 + (d0 / (d0 - d1)) * (p1 - p0);
  const double s1 = dot(cross(b - a, x - a), n), s2 = dot(cross(c - b, x - b), n), s3 = dot(cross(a - c, x - c), n);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}
}  // namespace

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5: the closest point by Voronoi regions.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm(p - (a + (d1 / (d1 - d3)) * ab));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm(p - (a + (d2 / (d2 - d6)) * ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double den = va + vb + vc;
  if (!(std::fabs(den) > 0)) {  // degenerate triangle: its edges decide
    return std::min({segment_segment_distance(p, p, a, b), segment_segment_distance(p, p, b, c),
                     segment_segment_distance(p, p, c, a)});
  }
  const double v = vb / den, w = vc / den;
  return norm(p - (a + v * ab + w * ac));
}

double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // Ericson 5.1.9, clamped to both segments; degenerate segments handled.
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return norm(r);
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), den = a * e - b * b;
      s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) { t = 0; s = std::clamp(-c / a, 0.0, 1.0); }
      else if (t > 1) { t = 1; s = std::clamp((b - c) / a, 0.0, 1.0); }
    }
  }
  return norm((p0 + s * d1) - (q0 + t * d2));
}

double triangle_triangle_distance(const Vec3 t[3], const Vec3 u[3]) {
  for (int i = 0; i < 3; ++i) {
    if (segment_crosses_triangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2])) return 0.0;
    if (segment_crosses_triangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2])) return 0.0;
  }
  double d = INFINITY;
  for (int i = 0; i < 3; ++i) {
    d = std::min(d, point_triangle_distance(t[i], u[0], u[1], u[2]));
    d = std::min(d, point_triangle_distance(u[i], t[0], t[1], t[2]));
    for (int j = 0; j < 3; ++j) d = std::min(d, segment_segment_distance(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3]));
  }
  return d;
}

}  // namespace clearance
