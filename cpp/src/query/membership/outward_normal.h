// A solid's outward unit normal at a point of one of its faces, placed: which side of a
// face the material is on, for the contact proofs.
#pragma once

#include "clearance/distance.h"
#include "compute/motion.h"
#include "prepare/body.h"

namespace clearance {

// Zero where the surface's normal is not defined (a pole, a free edge or vertex).
inline Vec3 outward_normal(const Body& b, const Witness& w) {
  if (w.face < 0) return {0, 0, 0};
  const Face& f = b.model().faces[w.face];
  if (f.free_edge || f.free_vertex) return {0, 0, 0};
  const SurfaceDerivatives d = evaluate_derivatives(f.surface, w.st.x, w.st.y);
  Vec3 n = cross(d.du, d.dv);
  const double len = norm(n);
  if (!(len > 0)) return {0, 0, 0};
  n = ((f.reversed ? -1.0 : 1.0) / len) * n;
  return rotate(b.placement(), n);
}

}  // namespace clearance
