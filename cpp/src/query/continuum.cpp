#include "query/continuum.h"

#include <algorithm>
#include <cmath>

#include "query/triangle_distance.h"

namespace clearance {

namespace {

using Kind = Analytic::Kind;

Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

Vec3 rotate(const compute::Motion& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

Analytic placed(const Analytic& a, const compute::Motion& m) {
  Analytic p = a;
  p.origin = rotate(m, a.origin) + Vec3{m[9], m[10], m[11]};
  p.axis = rotate(m, a.axis);
  return p;
}

// The axes' misalignment: |a - s b| with s = +-1 the closer sign (0 for parallel axes).
double tilt(const Vec3& a, const Vec3& b, double& s) {
  s = dot(a, b) >= 0 ? 1.0 : -1.0;
  return norm(a - s * b);
}

// Distance from point p to the line through o along unit d.
double to_line(const Vec3& p, const Vec3& o, const Vec3& d) { return norm(cross(p - o, d)); }

}  // namespace

double continuum_floor(const Analytic& a0, const compute::Motion& ma, const Analytic& b0, const compute::Motion& mb,
                       double scale, double magnitude) {
  if (a0.kind == Kind::none || a0.kind != b0.kind) return 0.0;
  const Analytic a = placed(a0, ma), b = placed(b0, mb);
  const double hair = 1e-9 * scale;  // what rounding may leave of an exact relation
  double s = 1, floor = 0, slack = 0;
  // How far the relation is off, as a bound on how much the 1-Lipschitz function
  // varies over the other face: misalignment times the scene's reach, plus offsets.
  const double reach = scale + magnitude + norm(a.origin) + norm(b.origin);
  switch (a.kind) {
    case Kind::plane: {  // height along the normal
      slack = tilt(a.axis, b.axis, s) * reach;
      floor = std::fabs(dot(a.axis, b.origin - a.origin));
      break;
    }
    case Kind::cylinder: {  // distance to the axis
      slack = tilt(a.axis, b.axis, s) * reach + to_line(b.origin, a.origin, a.axis);
      floor = std::fabs(a.radius - b.radius);
      break;
    }
    case Kind::sphere:  // distance to the centre: exact for any two spheres
      return std::max(0.0, std::fabs(a.radius - b.radius) - norm(a.origin - b.origin)) * (1 - 1e-12);
    case Kind::torus: {  // distance to the core circle
      slack = tilt(a.axis, b.axis, s) * reach + norm(a.origin - b.origin) + std::fabs(a.radius - b.radius);
      floor = std::fabs(a.minor - b.minor);
      break;
    }
    case Kind::cone: {  // signed offset across the generators: h = rho cos(angle) - n z sin(angle)
      slack = tilt(a.axis, b.axis, s) * reach + to_line(b.origin, a.origin, a.axis) +
              std::fabs(a.angle - b.angle) * reach;
      if (a.nappe * s != b.nappe) return 0.0;  // opening the other way: not parallel
      floor = std::fabs(dot(a.axis, b.origin - a.origin)) * std::sin(a.angle);
      break;
    }
    case Kind::none: return 0.0;
  }
  if (!(slack <= hair)) return 0.0;  // not the relation, only near it: nothing is constant
  return std::max(0.0, floor - slack) * (1 - 1e-12);
}

double point_floor(const Analytic& a0, const compute::Motion& ma, const Vec3& p) {
  const Analytic a = placed(a0, ma);
  double d = 0;
  switch (a.kind) {
    case Kind::plane: d = std::fabs(dot(a.axis, p - a.origin)); break;
    case Kind::cylinder: d = std::fabs(to_line(p, a.origin, a.axis) - a.radius); break;
    case Kind::sphere: d = std::fabs(norm(p - a.origin) - a.radius); break;
    case Kind::torus: {  // distance to the core circle, less the minor radius
      const double z = dot(a.axis, p - a.origin), rho = to_line(p, a.origin, a.axis);
      d = std::fabs(std::hypot(rho - a.radius, z) - a.minor);
      break;
    }
    case Kind::cone: {  // the 1-Lipschitz offset h, 0 on the face's nappe
      const double z = dot(a.axis, p - a.origin), rho = to_line(p, a.origin, a.axis);
      d = std::fabs(rho * std::cos(a.angle) - a.nappe * z * std::sin(a.angle));
      break;
    }
    case Kind::none: return 0.0;
  }
  return d * (1 - 1e-12);
}

double triangle_floor(const Analytic& a0, const compute::Motion& ma, const Vec3 tri[3]) {
  if (a0.kind != Kind::plane && a0.kind != Kind::cylinder && a0.kind != Kind::sphere) return 0.0;
  const Analytic a = placed(a0, ma);
  double lo = 0, hi = 0;  // the range of the distance function over the triangle
  if (a.kind == Kind::plane) {
    double h[3];
    for (int k = 0; k < 3; ++k) h[k] = dot(a.axis, tri[k] - a.origin);
    const double hmin = std::min({h[0], h[1], h[2]}), hmax = std::max({h[0], h[1], h[2]});
    return (hmin > 0 ? hmin : hmax < 0 ? -hmax : 0.0) * (1 - 1e-12);
  }
  if (a.kind == Kind::sphere) {
    lo = point_triangle_distance(a.origin, tri[0], tri[1], tri[2]);
    for (int k = 0; k < 3; ++k) hi = std::max(hi, norm(tri[k] - a.origin));
  } else {  // cylinder: the triangle seen along the axis, against the axis' point
    Vec3 q[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 w = tri[k] - a.origin;
      q[k] = w - dot(w, a.axis) * a.axis;
      hi = std::max(hi, norm(q[k]));
    }
    // The axis' point inside the projected triangle: r reaches 0 there.
    const double s0 = dot(cross(q[0], q[1]), a.axis), s1 = dot(cross(q[1], q[2]), a.axis), s2 = dot(cross(q[2], q[0]), a.axis);
    const bool inside = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
    lo = inside ? 0.0 : INFINITY;
    const Vec3 zero{};
    for (int k = 0; k < 3 && lo > 0; ++k) lo = std::min(lo, segment_segment_distance(zero, zero, q[k], q[(k + 1) % 3]));
  }
  const double d = lo > a.radius ? lo - a.radius : hi < a.radius ? a.radius - hi : 0.0;
  return d * (1 - 1e-12);
}

}  // namespace clearance
