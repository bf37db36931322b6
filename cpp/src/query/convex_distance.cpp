#include "query/convex_distance.h"

#include <algorithm>
#include <cmath>

namespace clearance {

namespace {

constexpr int kMaxSteps = 48;

// The point of the simplex y[0..n) (n <= 4) nearest the origin, by Johnson's
// sub-algorithm in its plain form: every face of the simplex whose affine hull's
// nearest point lies inside it (all barycentric weights > 0) is a candidate, and
// the nearest candidate is the answer. The simplex shrinks to that face.
Vec3 nearest_on_simplex(Vec3* y, int& n) {
  Vec3 best = y[0];
  int best_mask = 1;
  double best_d = dot(y[0], y[0]);
  for (int mask = 1; mask < (1 << n); ++mask) {
    int idx[4], k = 0;
    for (int i = 0; i < n; ++i)
      if (mask >> i & 1) idx[k++] = i;
    Vec3 v;
    if (k == 1) {
      v = y[idx[0]];
    } else {
      // v = y0 + sum mu_i e_i with e_i = y_i - y0, from the Gram system G mu = -E^T y0.
      const Vec3 y0 = y[idx[0]];
      Vec3 e[3];
      for (int i = 1; i < k; ++i) e[i - 1] = y[idx[i]] - y0;
      const int m = k - 1;
      double G[3][3], r[3], mu[3] = {0, 0, 0};
      for (int i = 0; i < m; ++i) {
        r[i] = -dot(e[i], y0);
        for (int j = 0; j < m; ++j) G[i][j] = dot(e[i], e[j]);
      }
      double det;
      if (m == 1) {
        det = G[0][0];
        if (!(det > 0)) continue;
        mu[0] = r[0] / det;
      } else if (m == 2) {
        det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
        if (!(det > 1e-24 * G[0][0] * G[1][1])) continue;  // degenerate: its edges stand in
        mu[0] = (r[0] * G[1][1] - G[0][1] * r[1]) / det;
        mu[1] = (G[0][0] * r[1] - G[1][0] * r[0]) / det;
      } else {
        const double c00 = G[1][1] * G[2][2] - G[1][2] * G[2][1], c01 = G[1][2] * G[2][0] - G[1][0] * G[2][2],
                     c02 = G[1][0] * G[2][1] - G[1][1] * G[2][0];
        det = G[0][0] * c00 + G[0][1] * c01 + G[0][2] * c02;
        if (!(det > 1e-24 * G[0][0] * G[1][1] * G[2][2])) continue;
        // Cramer's rule on the symmetric 3x3 system.
        auto solve3 = [&](int col) {
          double M[3][3];
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M[i][j] = j == col ? r[i] : G[i][j];
          return (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                  M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
        };
        for (int c = 0; c < 3; ++c) mu[c] = solve3(c);
      }
      double l0 = 1;
      bool inside = true;
      for (int i = 0; i < m; ++i) {
        l0 -= mu[i];
        inside = inside && mu[i] > 0;
      }
      if (!inside || !(l0 > 0)) continue;
      v = y0;
      for (int i = 0; i < m; ++i) v += mu[i] * e[i];
    }
    const double d = dot(v, v);
    if (d < best_d) { best_d = d; best = v; best_mask = mask; }
  }
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (best_mask >> i & 1) y[k++] = y[i];
  n = k;
  return best;
}

}  // namespace

ConvexGap convex_gap(const Vec3* a, int na, const Vec3* b, int nb, double tol, double enough) {
  ConvexGap out;
  Vec3 y[4] = {a[0] - b[0]};
  int n = 1;
  Vec3 v = y[0];
  out.upper = norm(v);
  out.lower = 0;
  for (int step = 0; step < kMaxSteps; ++step) {
    const double len = norm(v);
    out.upper = std::min(out.upper, len);
    if (!(len > 0)) { out.lower = out.upper = 0; return out; }  // the hulls meet
    // Support of A - B against v: A's lowest point and B's highest along v.
    int ia = 0, ib = 0;
    double lo_a = dot(v, a[0]), hi_b = dot(v, b[0]);
    for (int i = 1; i < na; ++i) {
      const double x = dot(v, a[i]);
      if (x < lo_a) { lo_a = x; ia = i; }
    }
    for (int i = 1; i < nb; ++i) {
      const double x = dot(v, b[i]);
      if (x > hi_b) { hi_b = x; ib = i; }
    }
    // The sets' projections on v / |v| are apart by this: a lower bound whatever v is.
    out.lower = std::max(out.lower, (lo_a - hi_b) / len);
    if (out.upper - out.lower <= tol || out.lower >= enough) break;
    const Vec3 w = a[ia] - b[ib];
    bool seen = false;  // no new support point: v is as near as this direction finds
    for (int i = 0; i < n; ++i) seen = seen || (y[i].x == w.x && y[i].y == w.y && y[i].z == w.z);
    if (seen || n == 4) break;
    y[n++] = w;
    v = nearest_on_simplex(y, n);
    // A full tetrahedron holds the origin: the hulls meet, to the rounding of a nearly
    // flat one (0 is a lower bound in any case).
    if (n == 4) { out.lower = out.upper = 0; return out; }
  }
  out.lower = std::max(out.lower, 0.0);
  return out;
}

}  // namespace clearance
