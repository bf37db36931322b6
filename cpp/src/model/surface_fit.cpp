#include "model/surface_fit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "nurbs/radial_deviation.h"

namespace clearance {

namespace {

constexpr int kSamples = 5;            // per direction
constexpr double kRelative = 1e-6;     // a cylinder's deviation accepted, of the radius
constexpr double kCircleRelative = 1e-9;  // a trim circle's: its arcs stand for the pcurve

// The centre of the circle through three points of a plane (zero where they are on a line).
bool circumcentre(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& out) {
  const Vec3 u = b - a, v = c - a, w = cross(u, v);
  const double ww = dot(w, w);
  if (!(ww > 1e-24 * dot(u, u) * dot(v, v))) return false;
  out = a + (1 / (2 * ww)) * (dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u));
  return true;
}

}  // namespace

bool fit_cylinder(const NurbsSurface& s, Analytic& out) {
  std::vector<Vec3> points, normals;
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const double u = s.u_min() + (s.u_max() - s.u_min()) * i / (kSamples - 1);
      const double v = s.v_min() + (s.v_max() - s.v_min()) * j / (kSamples - 1);
      const SurfaceDerivatives d = evaluate_derivatives(s, u, v);
      points.push_back(d.p);
      const Vec3 n = unit(cross(d.du, d.dv));
      if (norm(n) > 0.5) normals.push_back(n);
    }
  // The axis: normal to the two normals farthest from parallel.
  Vec3 axis;
  double best = 0;
  for (size_t i = 0; i < normals.size(); ++i)
    for (size_t j = i + 1; j < normals.size(); ++j)
      if (const double c = norm(cross(normals[i], normals[j])); c > best) best = c, axis = cross(normals[i], normals[j]);
  if (!(best > 1e-3)) return false;  // flat, or nearly
  axis = unit(axis);
  for (const Vec3& n : normals)
    if (!(std::fabs(dot(n, axis)) <= 1e-6)) return false;
  // Seen along the axis the samples lie on a circle: through the first, the farthest
  // from it, and the farthest from their line.
  std::vector<Vec3> q;
  for (const Vec3& p : points) q.push_back(p - dot(p, axis) * axis);
  const Vec3 a = q[0];
  Vec3 b = a, c = a;
  for (const Vec3& x : q)
    if (norm(x - a) > norm(b - a)) b = x;
  for (const Vec3& x : q)
    if (norm(cross(x - a, b - a)) > norm(cross(c - a, b - a))) c = x;
  Vec3 centre;
  if (!circumcentre(a, b, c, centre)) return false;
  const double radius = norm(a - centre);
  for (const Vec3& x : q)
    if (!(std::fabs(norm(x - centre) - radius) <= kRelative * radius)) return false;
  const double deviation = radial_deviation(s, centre, axis, radius);
  if (!(deviation <= kRelative * radius)) return false;
  out = Analytic{};
  out.kind = Analytic::Kind::cylinder;
  out.origin = centre;
  out.axis = axis;
  out.radius = radius;
  out.deviation = deviation;
  return true;
}

bool fit_circle(const NurbsSurface& curve, Vec3& circle, double& deviation) {
  if (curve.degree_v != 0 || curve.count_v != 1 || curve.count_u < 2) return false;
  Vec3 q[3], centre;
  for (int k = 0; k < 3; ++k)
    q[k] = evaluate(curve, curve.u_min() + (curve.u_max() - curve.u_min()) * k / 3.0, curve.v_min());
  if (!circumcentre(q[0], q[1], q[2], centre)) return false;
  const double radius = norm(q[0] - centre);
  deviation = radial_deviation(curve, centre, {0, 0, 1}, radius);
  if (!(deviation <= kCircleRelative * radius)) return false;
  circle = {centre.x, centre.y, radius};
  return true;
}

bool fit_plane(const NurbsSurface& s, Analytic& out) {
  if (s.degree_u != 1 || s.degree_v != 1 || s.count_u != 2 || s.count_v != 2 || s.rational) return false;
  const Vec3 p00 = (1 / s.pole(0, 0).w) * s.pole(0, 0).xyz(), p10 = (1 / s.pole(1, 0).w) * s.pole(1, 0).xyz();
  const Vec3 p01 = (1 / s.pole(0, 1).w) * s.pole(0, 1).xyz(), p11 = (1 / s.pole(1, 1).w) * s.pole(1, 1).xyz();
  const double reach = std::max({norm(p00), norm(p10), norm(p01), norm(p11)});
  const Vec3 n = cross(p10 - p00, p01 - p00);
  if (!(norm(p11 - p10 - p01 + p00) <= 1e-13 * reach) || !(norm(n) > 0)) return false;
  out = Analytic{};
  out.kind = Analytic::Kind::plane;
  out.origin = p00;
  out.axis = unit(n);
  return true;
}

}  // namespace clearance
