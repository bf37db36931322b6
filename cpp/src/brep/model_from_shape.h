// The brep adapter's entry, model_from_shape (clearance/shape_io.h): a TopoDS_Shape
// becomes a Model (clearance/model.h), to these tolerances.
#pragma once

#include "clearance/shape_io.h"

namespace clearance::brep {

// Relative tolerances, times the model size: the map counts as exact below
// kMapTolerance; trim polylines follow the pcurves to kTrimTolerance of the
// face's (s, t) domain diagonal, and to kTrimLength of the model's size in 3D
// (brep/trim_polylines.h): half a query's default relative tolerance
// (clearance/distance.h), so that a rim where a minimum lies can meet it.
constexpr double kMapTolerance = 1e-10;
// Plus this, times the model's largest coordinate: evaluating a surface 1e6 from the
// origin rounds by about 1e-10, which no map can beat (a small sphere there would
// otherwise count as inexact and be approximated, degree 9, a thousand poles).
constexpr double kMapRounding = 1e-14;
constexpr double kTrimTolerance = 1e-6;
constexpr double kTrimLength = 5e-7;
// An approximated face (no exact NURBS form) whose allowance exceeds this, times
// the model size, is refused and left out (its box bounds it): such a face is
// one OCCT's approximation could not follow (an offset past a curvature radius).
constexpr double kMaxAllowance = 1e-4;

}  // namespace clearance::brep
