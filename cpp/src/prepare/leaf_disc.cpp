#include "prepare/leaf_disc.h"

#include <algorithm>
#include <cmath>

#include "compute/kernel_types.h"
#include "prepare/body.h"

namespace clearance {

Vec3 unit_normal(const CellDisc& d) {
  const Vec3 n{d.n[0], d.n[1], d.n[2]};
  return (1.0 / norm(n)) * n;
}

std::vector<CellDisc> cell_discs(const Body& b) {
  const compute::BodyTables& t = b.tables();
  std::vector<CellDisc> out(t.ncells, CellDisc{});
  for (int fi = 0; fi < int(t.faces.size()); ++fi)
    for (int li = 0; li < t.faces[fi].nu * t.faces[fi].nv; ++li) {
      const compute::FaceTable& f = t.faces[fi];
      const int c = f.cell + li;
      if (b.grid().classes[c] == CELL_OUTSIDE) continue;
      const std::array<Vec3, 4> p = cell_geometry(b, fi, li).corner;
      CellDisc& d = out[c];
      const Vec3 m = 0.25 * (p[0] + p[1] + p[2] + p[3]);
      d.m[0] = m.x; d.m[1] = m.y; d.m[2] = m.z;
      Vec3 n = cross(p[3] - p[0], p[2] - p[1]);
      if (!(norm(n) > 0) || !std::isfinite(norm(n))) n = {1, 0, 0};  // a collapsed cell: any axis holds
      n = (1.0 / norm(n)) * n;
      d.n[0] = float(n.x); d.n[1] = float(n.y); d.n[2] = float(n.z);
      n = unit_normal(d);
      double h = 0, r = 0;
      for (const Vec3& x : p) {
        const double a = dot(n, x - m);
        h = std::max(h, std::fabs(a));
        r = std::max(r, norm((x - m) - a * n));
      }
      // K (float, and the motion's rounding on top, as the patches'), the grid points'
      // own rounding, and a hair for this arithmetic.
      const double grow = double(b.grid().k[4 * c + 3]) * kFloatK + double(f.eval_margin) + 1e-13 * (norm(m) + r);
      const bool finite = std::isfinite(h + r + grow + norm(m));
      d.h = finite ? compute::round_up(h + grow) : INFINITY;
      d.r = finite ? compute::round_up(r + grow) : INFINITY;
    }
  return out;
}

double disc_gap(const PlacedDisc& a, const PlacedDisc& b) {
  const Vec3 d = b.centre - a.centre;
  const double D = norm(d);
  if (!(D > 0)) return 0;
  const Vec3 u = (1.0 / D) * d;
  // The half-width along u of a disc placed by R: that of the body-frame disc along R^T u
  // (u . R (x - m) = R^T u . (x - m), whatever R's rounding).
  auto half_width = [&u](const PlacedDisc& p) {
    Vec3 v = u;
    if (p.frame) {
      const auto& R = *p.frame;
      v = {R[0] * u.x + R[3] * u.y + R[6] * u.z, R[1] * u.x + R[4] * u.y + R[7] * u.z, R[2] * u.x + R[5] * u.y + R[8] * u.z};
    }
    const double along = dot(v, p.n);
    return std::fabs(along) * p.h + std::sqrt(std::max(0.0, dot(v, v) - along * along)) * p.r;
  };
  const double g = D - half_width(a) - half_width(b);
  return std::isnan(g) ? -INFINITY : g;
}

}  // namespace clearance
