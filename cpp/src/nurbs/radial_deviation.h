// A certified bound of how far a rational surface strays from a cylinder (or, for a
// curve in a plane, from a circle): recognizing a STEP file's B-spline holes as the
// cylinders they are, with the recognition's error carried, not assumed.
#pragma once

#include "clearance/nurbs.h"

namespace clearance {

// The largest |rho(S(s, t)) - radius| over the whole surface, rho the distance to the
// line through `origin` along `axis`: an upper bound, rounding included;
// infinite where nothing bounds it (a non-positive weight, radius <= 0).
//
// Per Bezier piece (the net with every interior knot at full multiplicity),
// rho^2 - radius^2 = N / w^2 with N = |D|^2 - radius^2 w^2, D = the homogeneous net
// less w * origin, seen along the axis. N is a polynomial of twice the degrees; its
// Bernstein coefficients (products of Bernstein polynomials, exact in closed form)
// bound it, w is at least the least weight, and rho + radius >= radius.
// A curve in the plane (degree_v 0, one row of poles, z = 0) against axis (0, 0, 1)
// gives its distance from a circle's centre.
double radial_deviation(const NurbsSurface& s, const Vec3& origin, const Vec3& axis, double radius);

}  // namespace clearance
