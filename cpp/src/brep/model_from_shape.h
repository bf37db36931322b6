// The brep adapter's entry: a TopoDS_Shape becomes a Model (clearance/model.h).
#pragma once

#include <TopoDS_Shape.hxx>

#include "clearance/model.h"

namespace clearance::brep {

// Relative tolerances, times the model size: the map counts as exact below
// kMapTolerance; trim polylines follow the pcurves to kTrimTolerance of the
// face's (s, t) domain diagonal.
constexpr double kMapTolerance = 1e-10;
constexpr double kTrimTolerance = 1e-6;
// An approximated face (no exact NURBS form) whose allowance exceeds this, times
// the model size, is refused and left out (its box bounds it): such a face is
// one OCCT's approximation could not follow (an offset past a curvature radius).
constexpr double kMaxAllowance = 1e-4;

// Throws InputError for a null shape or one with nothing to measure. Faces,
// then edges no face uses, then vertices no edge uses (brep/free_elements.h).
// Those that cannot be converted are listed in Model::failed with the reason.
Model model_from_shape(const TopoDS_Shape& shape);

}  // namespace clearance::brep
