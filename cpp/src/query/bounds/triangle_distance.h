// Exact distance between two triangles in double (0 when they intersect), and the
// pieces it is made of, for the host's callers (the continua's floors, the tests):
// the functions themselves are the refinement kernel's (kernels/shared/patch_bound.h).
// The certified lower bound of a patch pair is this distance between their
// triangles minus both surface deviations K (Filip).
#pragma once

#include "clearance/vec.h"
#include "compute/kernel_types.h"

namespace clearance {

inline compute::D3 d3_of(const Vec3& v) { return compute::d3(v.x, v.y, v.z); }

inline double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return compute::point_triangle_distance(d3_of(p), d3_of(a), d3_of(b), d3_of(c));
}
inline double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  return compute::segment_segment_distance(d3_of(p0), d3_of(p1), d3_of(q0), d3_of(q1));
}
inline double triangle_triangle_distance(const Vec3 t[3], const Vec3 u[3]) {
  const compute::D3 x[3] = {d3_of(t[0]), d3_of(t[1]), d3_of(t[2])}, y[3] = {d3_of(u[0]), d3_of(u[1]), d3_of(u[2])};
  return compute::triangle_triangle_distance(x, y);
}

}  // namespace clearance
