// A placement x' = R x + t (compute::Motion: R row-major, then t) applied to points
// and to directions, written once for every query stage that places geometry.
#pragma once

#include "clearance/vec.h"
#include "compute/body_tables.h"

namespace clearance {

// R v: a direction (an axis, a derivative) placed.
inline Vec3 rotate(const compute::Motion& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

// R p + t: a point placed.
inline Vec3 place(const compute::Motion& m, const Vec3& p) { return rotate(m, p) + Vec3{m[9], m[10], m[11]}; }

}  // namespace clearance
