// Reading shapes: STEP, IGES and BREP files, and BREP strings from FreeCAD's
// Shape.exportBrepToString(). Every failure is an InputError naming the input.
#pragma once

#include <TopoDS_Shape.hxx>
#include <string>
#include <vector>

namespace clearance::brep {

TopoDS_Shape read_shape_file(const std::string& path);
TopoDS_Shape read_brep_string(const std::string& brep);

// The solids of a shape, in the order OCCT's explorer visits them (a file's order).
std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape);

}  // namespace clearance::brep
