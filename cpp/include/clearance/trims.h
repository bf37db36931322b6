// Point classification against a face's trim loops, in our (s, t) space.
#pragma once

#include <cmath>

#include "clearance/model.h"

namespace clearance {

// Even-odd rule over all loops of the face: outer loop and holes alike, so the
// loops' orientation does not matter. A face without loops is its whole domain.
bool inside_trims(const Face& face, Vec2 st);

// Distance from st to the nearest trim polyline segment (infinity without loops).
double distance_to_trims(const Face& face, Vec2 st);

// Within eps of a trim segment that lies on its exact pcurve (a straight
// pcurve: rectangle sides, lines of cylinders and cones, poles): such a point is
// on the face's boundary, hence on the face.
bool on_exact_trim(const Face& face, Vec2 st, double eps);

// How near an exact trim segment a point counts as on it: rounding of the face's
// parameter range.
inline double on_trim_eps(const Face& face) {
  const NurbsSurface& s = face.surface;
  return 1e-12 * (std::fabs(s.u_max() - s.u_min()) + std::fabs(s.v_max() - s.v_min()));
}

// On the face: inside the trims, or on an exact part of their boundary.
inline bool on_face(const Face& face, Vec2 st) {
  return inside_trims(face, st) || on_exact_trim(face, st, on_trim_eps(face));
}

}  // namespace clearance
