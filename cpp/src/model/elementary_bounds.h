// Second-derivative bounds of the elementary surfaces in closed form.
//
// A cylinder, cone, sphere or torus converted to NURBS is S(s, t) = E(u(s), v(t)),
// E the surface in its own angles and lengths and u, v the laws of the conversion
// (clearance/param_map.h). Then
//   S_ss = E_uu u'^2 + E_u u'',   S_st = E_uv u' v',   S_tt = E_vv v'^2 + E_v v''
// and every factor has a closed-form bound over a piece: |E_u| = |E_uu| = the radius
// of the parallel, |E_uv| its rate along v, and so on. These bounds are within a
// few percent of the truth, where the control net's (the quotient rule with the
// smallest weight, nurbs.h) is loose by 10-200x on rational arcs; the twist term
// |S_st| of a cylinder, 0 here, is what made its long cells' K large.
#pragma once

#include <vector>

#include "clearance/model.h"

namespace clearance {

// Tightens each piece's bounds (second_derivative_bounds of face.surface) to the
// closed form where the face lies exactly on an elementary surface through an exact
// map (both hold; the smaller is kept). Other faces are left as they are.
void tighten_elementary_bounds(const Face& face, std::vector<SpanBounds>& pieces);

}  // namespace clearance
