// A box that holds a shape, for bounds that must not miss any of it (a face left
// out of the model, a part in the assembly broadphase): OCCT's geometric box
// (control points of B-splines, closed forms of elementary surfaces and curves,
// never a triangulation, which cuts across curved faces), grown by the elements'
// tolerance.
#pragma once

#include <TopoDS_Shape.hxx>

#include "clearance/vec.h"

namespace clearance::brep {

// False when OCCT cannot give a finite box (an empty or damaged shape).
bool holding_box(const TopoDS_Shape& shape, Vec3& lo, Vec3& hi);

}  // namespace clearance::brep
