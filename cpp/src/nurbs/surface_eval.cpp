// Surface point and derivatives: homogeneous derivatives from the basis
// derivatives, then the rational quotient rule (Piegl & Tiller A4.4, to order 2).
#include <cmath>
#include <stdexcept>
#include <string>

#include "clearance/nurbs.h"
#include "nurbs/basis.h"

namespace clearance {

namespace {
struct H {  // homogeneous accumulator
  double x = 0, y = 0, z = 0, w = 0;
  void add(double f, const Vec4& p) { x += f * p.x; y += f * p.y; z += f * p.z; w += f * p.w; }
  Vec3 xyz() const { return {x, y, z}; }
};
}  // namespace

SurfaceDerivatives evaluate_derivatives(const NurbsSurface& s, double u, double v) {
  using namespace nurbs;
  const int p = s.degree_u, q = s.degree_v;
  const int su = find_span(s.knots_u, p, s.count_u, u);
  const int sv = find_span(s.knots_v, q, s.count_v, v);
  double Nu[3][16], Nv[3][16];
  basis_derivatives(s.knots_u, p, su, u, 2, Nu);
  basis_derivatives(s.knots_v, q, sv, v, 2, Nv);

  // A[k][l] = d^(k+l) / du^k dv^l of the homogeneous surface, k + l <= 2.
  H A[3][3];
  for (int i = 0; i <= p; ++i) {
    H row[3];
    for (int j = 0; j <= q; ++j) {
      const Vec4& P = s.pole(su - p + i, sv - q + j);
      for (int l = 0; l < 3; ++l) row[l].add(Nv[l][j], P);
    }
    for (int k = 0; k < 3; ++k)
      for (int l = 0; k + l < 3; ++l) {
        A[k][l].x += Nu[k][i] * row[l].x; A[k][l].y += Nu[k][i] * row[l].y;
        A[k][l].z += Nu[k][i] * row[l].z; A[k][l].w += Nu[k][i] * row[l].w;
      }
  }
  const double w = A[0][0].w;
  SurfaceDerivatives d;
  d.p = (1.0 / w) * A[0][0].xyz();
  d.du = (1.0 / w) * (A[1][0].xyz() - A[1][0].w * d.p);
  d.dv = (1.0 / w) * (A[0][1].xyz() - A[0][1].w * d.p);
  d.duu = (1.0 / w) * (A[2][0].xyz() - 2.0 * A[1][0].w * d.du - A[2][0].w * d.p);
  d.duv = (1.0 / w) * (A[1][1].xyz() - A[1][0].w * d.dv - A[0][1].w * d.du - A[1][1].w * d.p);
  d.dvv = (1.0 / w) * (A[0][2].xyz() - 2.0 * A[0][1].w * d.dv - A[0][2].w * d.p);
  return d;
}

Vec3 evaluate(const NurbsSurface& s, double u, double v) {
  using namespace nurbs;
  const int p = s.degree_u, q = s.degree_v;
  const int su = find_span(s.knots_u, p, s.count_u, u);
  const int sv = find_span(s.knots_v, q, s.count_v, v);
  double Nu[1][16], Nv[1][16];
  basis_derivatives(s.knots_u, p, su, u, 0, Nu);
  basis_derivatives(s.knots_v, q, sv, v, 0, Nv);
  H A;
  for (int i = 0; i <= p; ++i)
    for (int j = 0; j <= q; ++j) A.add(Nu[0][i] * Nv[0][j], s.pole(su - p + i, sv - q + j));
  return (1.0 / A.w) * A.xyz();
}

std::string validate(const NurbsSurface& s) {
  using nurbs::kMaxDegree;
  if (s.degree_u < 1 || s.degree_v < 1 || s.degree_u > kMaxDegree || s.degree_v > kMaxDegree)
    return "degree " + std::to_string(s.degree_u) + "x" + std::to_string(s.degree_v) +
           " outside 1.." + std::to_string(kMaxDegree);
  if (s.count_u <= s.degree_u || s.count_v <= s.degree_v) return "too few control points for the degree";
  if (int(s.knots_u.size()) != s.count_u + s.degree_u + 1 ||
      int(s.knots_v.size()) != s.count_v + s.degree_v + 1)
    return "knot vector length does not match control points and degree";
  if (int(s.poles.size()) != s.count_u * s.count_v) return "control point count mismatch";
  for (const auto* k : {&s.knots_u, &s.knots_v})
    for (size_t i = 0; i + 1 < k->size(); ++i)
      if (!std::isfinite((*k)[i]) || (*k)[i] > (*k)[i + 1]) return "knots not finite and non-decreasing";
  if (!(s.u_max() > s.u_min()) || !(s.v_max() > s.v_min())) return "empty parameter domain";
  for (const Vec4& P : s.poles) {
    if (!std::isfinite(P.x) || !std::isfinite(P.y) || !std::isfinite(P.z) || !std::isfinite(P.w))
      return "control point with NaN or infinite coordinate";
    if (!(P.w > 0)) return "non-positive weight " + std::to_string(P.w);
  }
  return {};
}

}  // namespace clearance
