// The map between our NURBS parameters (s, t) and the original face's (u, v).
//
// Converting a face to NURBS keeps the parametrization of B-spline, Bezier and
// planar faces, but a circular direction (cylinder, cone, sphere, torus,
// revolution, extruded circle or ellipse) becomes rational quadratic arcs whose
// parameter is not the angle, and a hyperbola (x = a cosh u, y = b sinh u)
// becomes one rational quadratic arc with middle weight cosh(h_u) whose
// parameter is not u either. Every such conversion is separable, u depends on
// s alone and v on t alone, and per knot span it is affine, the half-angle
// law of a circular arc, or its hyperbolic twin:
//   u = m_u + 2 atan(((s - m_s) / h_s) tan(h_u / 2))     (half_angle)
//   u = m_u + 2 atanh(((s - m_s) / h_s) tanh(h_u / 2))   (hyperbolic)
// (m the span's centre, h its half length). Results are reported in the
// original (u, v), as FreeCAD's Face.valueAt(u, v) takes them.
#pragma once

#include <vector>

#include "clearance/vec.h"

namespace clearance {

enum class ParamLaw { affine, half_angle, hyperbolic };

struct ParamSpan {
  double s0 = 0, s1 = 0;  // our parameter range
  double u0 = 0, u1 = 0;  // the original parameter range it maps onto
  ParamLaw law = ParamLaw::affine;
};

// One direction's map: spans sorted by s, contiguous. Empty means identity.
struct ParamMap1D {
  std::vector<ParamSpan> spans;
  double to_original(double s) const;
  double from_original(double u) const;
  // Bounds over u in [u0, u1] of the inverse map s(u): d1 >= |ds/du|, d2 >= |d2s/du2|
  // (rounded up). `smooth` is false when ds/du jumps at a span joint inside the
  // interval, where d2 says nothing of the bend: the caller must not rely on it.
  void inverse_derivative_bounds(double u0, double u1, double& d1, double& d2, bool& smooth) const;
  // The same for the map itself over s in [s0, s1]: d1 >= |du/ds|, d2 >= |d2u/ds2|.
  void derivative_bounds(double s0, double s1, double& d1, double& d2, bool& smooth) const;
};

struct ParamMap {
  ParamMap1D u, v;
  bool exact = true;  // false when no law reproduced the original surface (see conversion_deviation)
  Vec2 to_original(Vec2 st) const { return {u.to_original(st.x), v.to_original(st.y)}; }
  Vec2 from_original(Vec2 uv) const { return {u.from_original(uv.x), v.from_original(uv.y)}; }
};

}  // namespace clearance
