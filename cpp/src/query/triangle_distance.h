// Exact distance between two triangles in double (0 when they intersect), and
// the pieces it is made of. The certified lower bound of a patch pair is this
// distance between their triangles minus both surface deviations K (Filip).
#pragma once

#include "clearance/vec.h"

namespace clearance {

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);
double triangle_triangle_distance(const Vec3 t[3], const Vec3 u[3]);

}  // namespace clearance
