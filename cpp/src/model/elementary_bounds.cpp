#include "model/elementary_bounds.h"

#include <algorithm>
#include <cmath>

namespace clearance {

namespace {

// The range of cos over [a, b].
void cos_range(double a, double b, double& lo, double& hi) {
  lo = std::min(std::cos(a), std::cos(b));
  hi = std::max(std::cos(a), std::cos(b));
  // An extreme of cos inside: a multiple of pi.
  for (double k = std::ceil(a / M_PI); k * M_PI <= b; k += 1) {
    if (std::fmod(std::fabs(k), 2.0) == 0) hi = 1; else lo = -1;
    if (lo == -1 && hi == 1) break;
  }
}

double max_abs_cos(double a, double b) {
  double lo, hi;
  cos_range(a, b, lo, hi);
  return std::max(std::fabs(lo), std::fabs(hi));
}

double max_abs_sin(double a, double b) { return max_abs_cos(a - M_PI / 2, b - M_PI / 2); }

double distance_to_axis(const Analytic& e, const Vec3& p) {
  const Vec3 w = p - e.origin;
  return norm(w - dot(w, e.axis) * e.axis);
}

// Bounds of |E_u|, |E_v|, |E_uu|, |E_uv|, |E_vv| over the piece (u in [u0, u1], v in
// [v0, v1]; the cone's parallels measured on the surface at the piece's two v ends).
struct Natural {
  double u = 0, v = 0, uu = 0, uv = 0, vv = 0;
};

bool natural_bounds(const Face& face, double s0, double s1, double t0, double t1, Natural& n) {
  const Analytic& e = face.analytic;
  const double v0 = face.param_map.v.to_original(t0), v1 = face.param_map.v.to_original(t1);
  switch (e.kind) {
    case Analytic::Kind::plane:  // E = O + u X + v Y
      n = {1, 1, 0, 0, 0};
      return true;
    case Analytic::Kind::cylinder:  // E = O + r (cos u X + sin u Y) + v Z
      n = {e.radius, 1, e.radius, 0, 0};
      return true;
    case Analytic::Kind::cone: {  // E = O + (R + v sin a)(cos u X + sin u Y) + v cos a Z
      // The parallel's radius is affine in v, v monotone in t: largest at a t end.
      const double sm = 0.5 * (s0 + s1);
      const double rho = std::max(distance_to_axis(e, evaluate(face.surface, sm, t0)),
                                  distance_to_axis(e, evaluate(face.surface, sm, t1)));
      n = {rho, 1, rho, std::sin(e.angle), 0};
      return true;
    }
    case Analytic::Kind::sphere: {  // E = O + r cos v (cos u X + sin u Y) + r sin v Z
      const double c = max_abs_cos(std::min(v0, v1), std::max(v0, v1)), s = max_abs_sin(std::min(v0, v1), std::max(v0, v1));
      n = {e.radius * c, e.radius, e.radius * c, e.radius * s, e.radius};
      return true;
    }
    case Analytic::Kind::torus: {  // E = O + (R + r cos v)(cos u X + sin u Y) + r sin v Z
      double lo, hi;
      cos_range(std::min(v0, v1), std::max(v0, v1), lo, hi);
      const double rho = std::max(std::fabs(e.radius + e.minor * lo), std::fabs(e.radius + e.minor * hi));
      const double s = max_abs_sin(std::min(v0, v1), std::max(v0, v1));
      n = {rho, e.minor, rho, e.minor * s, e.minor};
      return true;
    }
    case Analytic::Kind::none: break;
  }
  return false;
}

}  // namespace

void tighten_elementary_bounds(const Face& face, std::vector<SpanBounds>& pieces) {
  if (face.analytic.kind == Analytic::Kind::none || face.approximated || !face.param_map.exact) return;
  // The NURBS is the surface to its conversion's rounding (conversion_deviation, some
  // 1e-16 of the size): the bound is of the exact surface, and the queries' rounding
  // margin (1e-13 of the scene) covers that difference. A larger one: not ours to use.
  const double scale = face.analytic.radius + face.analytic.minor + norm(face.analytic.origin) + 1.0;
  if (!(face.conversion_deviation <= 1e-14 * scale)) return;
  constexpr double kSafety = 1 + 1e-9;  // the closed forms in double, and pi's rounding
  for (SpanBounds& b : pieces) {
    double u1, u2, v1, v2;
    bool smooth_u, smooth_v;
    face.param_map.u.derivative_bounds(b.u0, b.u1, u1, u2, smooth_u);
    face.param_map.v.derivative_bounds(b.v0, b.v1, v1, v2, smooth_v);
    Natural n;
    if (!smooth_u || !smooth_v || !natural_bounds(face, b.u0, b.u1, b.v0, b.v1, n)) continue;
    const double ss = kSafety * (n.uu * u1 * u1 + n.u * u2);
    const double st = kSafety * (n.uv * u1 * v1);
    const double tt = kSafety * (n.vv * v1 * v1 + n.v * v2);
    if (!std::isfinite(ss) || !std::isfinite(st) || !std::isfinite(tt)) continue;
    // A coordinate is at most the norm.
    auto tight = [](Vec3& axis, double m) { axis = {std::min(axis.x, m), std::min(axis.y, m), std::min(axis.z, m)}; };
    b.norm_uu = std::min(b.norm_uu, ss);
    b.norm_uv = std::min(b.norm_uv, st);
    b.norm_vv = std::min(b.norm_vv, tt);
    tight(b.axis_uu, ss);
    tight(b.axis_uv, st);
    tight(b.axis_vv, tt);
  }
}

}  // namespace clearance
