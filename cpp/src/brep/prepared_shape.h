// The placed OCCT shape of a PreparedShape (clearance/measure.h): what the
// classification and the witnesses' check ask, since the NURBS model does not hold
// the original's solids and tolerances.
#pragma once

#include "clearance/measure.h"

namespace clearance::brep {

// The placed OCCT shape (the body's placement applied).
TopoDS_Shape placed_shape(const PreparedShape& p);

}  // namespace clearance::brep
