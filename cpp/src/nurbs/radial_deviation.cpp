#include "nurbs/radial_deviation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "nurbs/basis.h"

namespace clearance {

namespace {

double binomial(int n, int k) {
  double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// The non-empty spans' first knot indices k (knots[k] < knots[k + 1]), degree <= k < count.
std::vector<int> spans(const std::vector<double>& knots, int degree, int count) {
  std::vector<int> out;
  for (int k = degree; k < count; ++k)
    if (knots[k] < knots[k + 1]) out.push_back(k);
  return out;
}

}  // namespace

double radial_deviation(const NurbsSurface& s0, const Vec3& origin, const Vec3& axis0, double radius) {
  const Vec3 axis = unit(axis0);  // unit to a few ulps, which the rounding term covers
  if (!(radius > 0) || !(norm(axis) > 0.5)) return INFINITY;
  for (const Vec4& q : s0.poles)
    if (!(q.w > 0) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return INFINITY;
  const NurbsSurface s = bezier_form(s0);
  const int p = s.degree_u, q = s.degree_v;
  if (p > nurbs::kMaxDegree || q > nurbs::kMaxDegree) return INFINITY;
  // c(n, i, k) = C(n, i) C(n, k) / C(2n, i + k): B^n_i B^n_k = c B^2n_(i+k).
  auto product = [](int n, int i, int k) { return binomial(n, i) * binomial(n, k) / binomial(2 * n, i + k); };
  double worst = 0;
  for (int ku : spans(s.knots_u, p, s.count_u))
    for (int kv : spans(s.knots_v, q, s.count_v)) {
      // The piece's net: D (the radial part of the homogeneous point less w origin) and w.
      std::vector<Vec3> D;
      std::vector<double> W;
      double max_d = 0, max_w = 0, min_w = INFINITY, rounding = 0;
      for (int i = 0; i <= p; ++i)
        for (int j = 0; j <= q; ++j) {
          const Vec4& P = s.pole(ku - p + i, kv - q + j);
          Vec3 d = P.xyz() - P.w * origin;
          d = d - dot(d, axis) * axis;
          D.push_back(d);
          W.push_back(P.w);
          max_d = std::max(max_d, norm(d));
          max_w = std::max(max_w, P.w), min_w = std::min(min_w, P.w);
          rounding = std::max(rounding, 1e-15 * (norm(P.xyz()) + P.w * norm(origin)));
        }
      double top = 0;  // the largest |Bernstein coefficient| of N
      for (int a = 0; a <= 2 * p; ++a)
        for (int b = 0; b <= 2 * q; ++b) {
          double h = 0;
          for (int i = std::max(0, a - p); i <= std::min(p, a); ++i)
            for (int j = std::max(0, b - q); j <= std::min(q, b); ++j) {
              const int x = i * (q + 1) + j, y = (a - i) * (q + 1) + (b - j);
              h += product(p, i, a - i) * product(q, j, b - j) * (dot(D[x], D[y]) - radius * radius * W[x] * W[y]);
            }
          top = std::max(top, std::fabs(h));
        }
      // Each coefficient is a convex combination of terms (Vandermonde): its rounding is
      // a term's, from D's (the poles' magnitude) and the products' own.
      const double scale = max_d * max_d + radius * radius * max_w * max_w;
      const double error = 3 * max_d * rounding + rounding * rounding + 1e-13 * scale;
      worst = std::max(worst, (top + error) / (min_w * min_w * radius));
    }
  return worst * (1 + 1e-12);
}

}  // namespace clearance
