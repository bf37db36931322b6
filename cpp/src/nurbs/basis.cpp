#include "nurbs/basis.h"

#include <algorithm>

namespace clearance::nurbs {

int find_span(const std::vector<double>& knots, int degree, int count, double x) {
  if (x >= knots[count]) {
    int k = count - 1;  // last non-empty span ending at the domain's right end
    while (k > degree && knots[k] == knots[k + 1]) --k;
    return k;
  }
  if (x <= knots[degree]) {
    int k = degree;
    while (k < count - 1 && knots[k] == knots[k + 1]) ++k;
    return k;
  }
  auto it = std::upper_bound(knots.begin() + degree, knots.begin() + count + 1, x);
  return int(it - knots.begin()) - 1;
}

void basis_derivatives(const std::vector<double>& U, int p, int span, double x, int order,
                       double ders[][16]) {
  for (int k = p + 1; k <= order; ++k)  // derivatives above the degree vanish
    for (int j = 0; j <= p; ++j) ders[k][j] = 0.0;
  order = std::min(order, p);
  double ndu[16][16], a[2][16], left[16], right[16];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = x - U[span + 1 - j];
    right[j] = U[span + j] - x;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= order; ++k) {
      double d = 0.0;
      int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      int j1 = rk >= -1 ? 1 : -rk;
      int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= order; ++k) {
    for (int j = 0; j <= p; ++j) ders[k][j] *= f;
    f *= (p - k);
  }
}

}  // namespace clearance::nurbs
