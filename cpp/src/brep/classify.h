// Classification of a body pair from its certified distance (DESIGN.md 3.6):
// clear, contact (touching within tolerance, nothing inside the other),
// interference (volumes overlap, volume on request; or a shell or wire passes
// into a solid), containment (one side inside a solid of the other without
// surface contact; a point inside a solid too), undetermined (a query that
// stopped early with lower <= tolerance < upper, nothing inside the other). Needs the OCCT shapes: solids are tested
// with BRepClass3d and Boolean common, which the NURBS model does not hold.
#pragma once

#include <TopoDS_Shape.hxx>
#include <memory>
#include <string>
#include <vector>

#include "brep/prepared_shape.h"
#include "clearance/distance.h"

namespace clearance::brep {

struct Classification {
  std::string status;             // "clear", "contact", "interference", "containment", "undetermined"
  double overlap_volume = -1;     // when asked and both are solids; -1 otherwise
};

// `a` may be null for a point query, the point being r.w1 (then clear, contact or containment).
Classification classify(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume);

}  // namespace clearance::brep
