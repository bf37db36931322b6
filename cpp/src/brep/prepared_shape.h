// The placed OCCT shape of a PreparedShape (clearance/measure.h): what the
// classification and the witnesses' check ask, since the NURBS model does not hold
// the original's solids and tolerances.
#pragma once

#include "clearance/measure.h"

namespace clearance::brep {

// A shape moved by a row-major 3x4 placement (rotation rows, then translation), as
// a location, not a copy: placements are rigid.
TopoDS_Shape placed_shape(const TopoDS_Shape& shape, const std::array<double, 12>& m);

// The placed OCCT shape (the body's placement applied).
TopoDS_Shape placed_shape(const PreparedShape& p);

}  // namespace clearance::brep
