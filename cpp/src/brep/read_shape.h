// Reading shapes: STEP, IGES and BREP files, and BREP strings from FreeCAD's
// Shape.exportBrepToString(). Every failure is an InputError naming the input.
#pragma once

#include <TopoDS_Shape.hxx>
#include <string>

namespace clearance::brep {

TopoDS_Shape read_shape_file(const std::string& path);
TopoDS_Shape read_brep_string(const std::string& brep);

}  // namespace clearance::brep
