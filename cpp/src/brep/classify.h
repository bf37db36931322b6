// Classification of a body pair from its certified distance into a ContactStatus
// (clearance/measure.h says what each means). Needs the OCCT shapes: solids are
// tested with BRepClass3d and Boolean common, which the NURBS model does not hold.
#pragma once

#include "clearance/measure.h"

namespace clearance::brep {

// `a` may be null for a point query, the point being r.w1 (then clear, contact or containment).
// want_volume: the common volume of interfering or nested solids too, its Boolean
// stopped after volume_seconds (brep/overlap.h).
Classification classify(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume,
                        double volume_seconds = 30);

}  // namespace clearance::brep
