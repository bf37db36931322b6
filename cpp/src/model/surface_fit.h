// Elementary surfaces recognized in NURBS data: a STEP exporter writes a drilled hole
// as a rational B-spline, a converter a plane as a bilinear patch, and the surface no
// longer says what it is. A cylinder's fit is a guess from samples; what makes it
// usable is the proven bound of its deviation (nurbs/radial_deviation.h), which every
// bound that uses the fit carries. A plane is exact or nothing.
#pragma once

#include "clearance/model.h"

namespace clearance {

// A cylinder the surface lies on within `deviation`, at most 1e-6 of its radius:
// the axis from its sampled normals (all normal to it), the radius and the axis'
// point from a circle through three samples seen along it. False for anything else
// (a plane, a sphere, a freeform face).
bool fit_cylinder(const NurbsSurface& s, Analytic& out);

// A circle a curve in the plane (a NURBS of degree_v 0, one row of poles, z = 0) lies
// on within `deviation`, at most 1e-9 of its radius: (s, t, radius), from three of its
// points, with the proven bound. False for anything else (a line, an ellipse).
bool fit_circle(const NurbsSurface& curve, Vec3& circle, double& deviation);

// A polynomial bilinear patch whose net is a parallelogram (to rounding) is a plane
// exactly, with an affine map: the plane through its first pole.
bool fit_plane(const NurbsSurface& s, Analytic& out);

}  // namespace clearance
