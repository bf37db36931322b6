#include "query/patch.h"

#include <algorithm>
#include <cmath>

#include "query/triangle_distance.h"

namespace clearance {

Vec3 placed_point(const Body& b, int fi, double s, double t) {
  const Vec3 p = evaluate(b.model.faces[fi].surface, s, t);
  const auto& m = b.placement;
  return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[9], m[3] * p.x + m[4] * p.y + m[5] * p.z + m[10],
          m[6] * p.x + m[7] * p.y + m[8] * p.z + m[11]};
}

namespace {
void box_of(const Patch& p, Vec3& lo, Vec3& hi) {
  lo = hi = p.corner[0];
  for (const Vec3& c : p.corner) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = max(hi, c);
  }
  const Vec3 e{p.k, p.k, p.k};
  lo = lo - e;
  hi = hi + e;
}
}  // namespace

double patch_lower_bound(const Patch& a, const Patch& b, double margin) {
  Vec3 alo, ahi, blo, bhi;
  box_of(a, alo, ahi);
  box_of(b, blo, bhi);
  const Vec3 gap{std::max({0.0, alo.x - bhi.x, blo.x - ahi.x}), std::max({0.0, alo.y - bhi.y, blo.y - ahi.y}),
                 std::max({0.0, alo.z - bhi.z, blo.z - ahi.z})};
  const double box = norm(gap);
  // Triangles (c0, c1, c3) and (c0, c3, c2): the same diagonal as the leaf kernels' interpolant.
  const Vec3 ta[2][3] = {{a.corner[0], a.corner[1], a.corner[3]}, {a.corner[0], a.corner[3], a.corner[2]}};
  const Vec3 tb[2][3] = {{b.corner[0], b.corner[1], b.corner[3]}, {b.corner[0], b.corner[3], b.corner[2]}};
  double tri = INFINITY;
  for (const auto& x : ta)
    for (const auto& y : tb) tri = std::min(tri, triangle_triangle_distance(x, y));
  return std::max(0.0, std::max(box, tri - a.k - b.k) - margin);
}

int split_patch(const Body& body, const Patch& p, Patch out[4]) {
  const double sm = 0.5 * (p.s0 + p.s1), tm = 0.5 * (p.t0 + p.t1);
  const double ss[3] = {p.s0, sm, p.s1}, ts[3] = {p.t0, tm, p.t1};
  Vec3 g[3][3];
  g[0][0] = p.corner[0];
  g[2][0] = p.corner[1];
  g[0][2] = p.corner[2];
  g[2][2] = p.corner[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if ((i == 1 || j == 1)) g[i][j] = placed_point(body, p.face, ss[i], ts[j]);
  const compute::FaceTable& f = body.tables.faces[p.face];
  int n = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      Patch q;
      q.face = p.face;
      q.s0 = ss[a]; q.s1 = ss[a + 1]; q.t0 = ts[b]; q.t1 = ts[b + 1];
      q.corner = {g[a][b], g[a + 1][b], g[a][b + 1], g[a + 1][b + 1]};
      q.k = p.k * 0.25;
      q.inside = p.inside;
      if (!q.inside) {
        const int cls = compute::classify_cell(f, body.tables.segs.data(), q.s0, q.s1, q.t0, q.t1);
        if (cls == CELL_OUTSIDE) continue;
        q.inside = cls == CELL_INSIDE;
      }
      out[n++] = q;
    }
  return n;
}

}  // namespace clearance
