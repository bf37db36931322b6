// A placement x' = R x + t (compute::Motion: R row-major, then t) applied to points
// and to directions, written once for every stage that places geometry (the
// preparation, the queries, the witnesses' check on the OCCT shape).
#pragma once

#include <algorithm>
#include <cmath>

#include "clearance/vec.h"
#include "compute/body_tables.h"
#include "compute/kernel_types.h"

namespace clearance {

// R v: a direction (an axis, a derivative) placed.
inline Vec3 rotate(const compute::Motion& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

// R p + t: a point placed.
inline Vec3 place(const compute::Motion& m, const Vec3& p) { return rotate(m, p) + Vec3{m[9], m[10], m[11]}; }

// R^T (p - t): a placed point back in its body's frame (R is a rotation).
inline Vec3 unplace(const compute::Motion& m, const Vec3& p) {
  const Vec3 d = p - Vec3{m[9], m[10], m[11]};
  return {m[0] * d.x + m[3] * d.y + m[6] * d.z, m[1] * d.x + m[4] * d.y + m[7] * d.z, m[2] * d.x + m[5] * d.y + m[8] * d.z};
}

// The float box that holds a body-frame box [lo, hi] once placed: its eight corners
// placed, each coordinate x widened by grow(x) for the motion's rounding, then rounded
// outward. A coordinate that is not finite (an unknown box) spans the whole axis.
template <class Grow>
compute::Box placed_box(const compute::Motion& m, const Vec3& lo, const Vec3& hi, Grow grow) {
  compute::Box out = compute::empty_box();
  for (int c = 0; c < 8; ++c) {
    const Vec3 q = place(m, {c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
    const double placed[3] = {q.x, q.y, q.z};
    for (int k = 0; k < 3; ++k) {
      const double x = placed[k];
      const bool finite = std::isfinite(x);
      out.lo[k] = std::min(out.lo[k], finite ? compute::round_down(x - grow(x)) : -INFINITY);
      out.hi[k] = std::max(out.hi[k], finite ? compute::round_up(x + grow(x)) : INFINITY);
    }
  }
  return out;
}

// The gap between two (world) boxes, 0 where they meet or a coordinate is not finite: a
// lower bound of the distance between what they hold.
inline double box_gap(const compute::Box& a, const compute::Box& b) {
  double g2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, double(a.lo[k]) - double(b.hi[k]), double(b.lo[k]) - double(a.hi[k])});
    g2 += g * g;
  }
  return std::isfinite(g2) ? std::sqrt(g2) : 0.0;
}

// The box of a point, rounded outward to floats.
inline compute::Box point_box(const Vec3& p) {
  return {{compute::round_down(p.x), compute::round_down(p.y), compute::round_down(p.z)},
          {compute::round_up(p.x), compute::round_up(p.y), compute::round_up(p.z)}};
}

// Whether a point lies in a (world) box, its faces included.
inline bool box_contains(const compute::Box& box, const Vec3& p) {
  return p.x >= box.lo[0] && p.x <= box.hi[0] && p.y >= box.lo[1] && p.y <= box.hi[1] && p.z >= box.lo[2] && p.z <= box.hi[2];
}

}  // namespace clearance
