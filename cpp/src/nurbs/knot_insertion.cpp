// Knot insertion (Boehm; Piegl & Tiller A5.1) on the homogeneous net, which keeps
// the surface exactly, rational or not. Used to cut knot spans into pieces whose
// control nets hug the surface more closely (the net converges to the surface
// quadratically in the piece size), so that bounds taken from the net tighten.
#include <algorithm>

#include "clearance/nurbs.h"

namespace clearance {

namespace {

// Inserts x once along u (dir 0) or v (dir 1).
void insert(NurbsSurface& s, int dir, double x) {
  std::vector<double>& U = dir == 0 ? s.knots_u : s.knots_v;
  const int p = dir == 0 ? s.degree_u : s.degree_v;
  const int n = dir == 0 ? s.count_u : s.count_v;        // control points along dir
  const int m = dir == 0 ? s.count_v : s.count_u;        // rows across
  const int k = int(std::upper_bound(U.begin(), U.end(), x) - U.begin()) - 1;  // U[k] <= x < U[k+1]
  auto at = [&](const std::vector<Vec4>& poles, int along, int across, int count_v) -> const Vec4& {
    return dir == 0 ? poles[size_t(along) * count_v + across] : poles[size_t(across) * count_v + along];
  };
  const int new_cu = dir == 0 ? s.count_u + 1 : s.count_u, new_cv = dir == 0 ? s.count_v : s.count_v + 1;
  std::vector<Vec4> Q(size_t(new_cu) * new_cv);
  for (int r = 0; r < m; ++r)
    for (int i = 0; i <= n; ++i) {
      Vec4 q;
      if (i <= k - p) {
        q = at(s.poles, i, r, s.count_v);
      } else if (i >= k + 1) {
        q = at(s.poles, i - 1, r, s.count_v);
      } else {
        const double a = (x - U[i]) / (U[i + p] - U[i]);
        const Vec4 &P0 = at(s.poles, i - 1, r, s.count_v), &P1 = at(s.poles, i, r, s.count_v);
        q = {(1 - a) * P0.x + a * P1.x, (1 - a) * P0.y + a * P1.y, (1 - a) * P0.z + a * P1.z, (1 - a) * P0.w + a * P1.w};
      }
      (dir == 0 ? Q[size_t(i) * new_cv + r] : Q[size_t(r) * new_cv + i]) = q;
    }
  U.insert(U.begin() + k + 1, x);
  s.poles.swap(Q);
  s.count_u = new_cu;
  s.count_v = new_cv;
}

}  // namespace

NurbsSurface split_spans(const NurbsSurface& s, int pieces_u, int pieces_v) {
  NurbsSurface out = s;
  for (int dir = 0; dir < 2; ++dir) {
    const int pieces = dir == 0 ? pieces_u : pieces_v;
    if (pieces < 2) continue;
    const std::vector<double>& U = dir == 0 ? s.knots_u : s.knots_v;
    const int p = dir == 0 ? s.degree_u : s.degree_v, n = dir == 0 ? s.count_u : s.count_v;
    std::vector<double> cuts;
    for (int k = p; k < n; ++k)
      if (U[k] < U[k + 1])
        for (int i = 1; i < pieces; ++i) cuts.push_back(U[k] + (U[k + 1] - U[k]) * i / pieces);
    for (double x : cuts) insert(out, dir, x);
  }
  return out;
}

NurbsSurface bezier_form(const NurbsSurface& s) {
  NurbsSurface out = s;
  for (int dir = 0; dir < 2; ++dir) {
    const int p = dir == 0 ? s.degree_u : s.degree_v;
    // The interior knots are U[p + 1 .. count - 1]; k is a knot's first occurrence
    // (insertion puts the new one after it).
    for (int k = p + 1; p > 0;) {
      const std::vector<double>& U = dir == 0 ? out.knots_u : out.knots_v;
      if (k >= (dir == 0 ? out.count_u : out.count_v)) break;
      int multiplicity = 0;
      while (size_t(k + multiplicity) < U.size() && U[k + multiplicity] == U[k]) ++multiplicity;
      if (multiplicity < p) insert(out, dir, U[k]);
      else k += multiplicity;
    }
  }
  return out;
}

}  // namespace clearance
