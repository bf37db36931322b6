// Shapes in and out (the OCCT side of the public API): reading STEP, IGES and BREP
// files and BREP strings, a shape's solids and their names in an assembly, a box that
// holds a shape, its faces' NURBS model, and a mesh for pictures.
#pragma once

#include <TopoDS_Shape.hxx>
#include <array>
#include <string>
#include <vector>

#include "clearance/model.h"
#include "clearance/vec.h"

namespace clearance::brep {

// Reading shapes: STEP, IGES and BREP files, and BREP strings from FreeCAD's
// Shape.exportBrepToString(). Every failure is an InputError naming the input.
TopoDS_Shape read_shape_file(const std::string& path);
TopoDS_Shape read_brep_string(const std::string& brep);

// The solids of a shape, in the order OCCT's explorer visits them (a file's order).
std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape);

// The solids of a CAD file, each named as an assembly tree names it: the path of
// product names from the file's top product down to the part (STEP, through
// OCCT's XCAF document: "as1/rod-assembly/nut"), with "[k]" after a product that
// a level holds more than once ("nut-bolt-assembly[2]/bolt"). A part whose shape
// holds several solids names them "/SolidN"; a shape without solids (shells,
// faces) is one part. Files without product structure (IGES, BREP) give
// "SolidN", or "" for a single part. Instances of one product are one shape,
// placed apart: a check prepares it once.
struct NamedSolid {
  std::string name;
  TopoDS_Shape shape;                // in its product's own frame
  std::array<double, 12> placement;  // where the file puts it: x' = R x + t, R row-major then t
  int instance_of = 0;               // the first solid that is this one's shape (its own index if none before)
};
std::vector<NamedSolid> read_named_solids_file(const std::string& path);

// A box that holds a shape, for bounds that must not miss any of it (a face left
// out of the model, a part in the assembly broadphase): OCCT's geometric box
// (control points of B-splines, closed forms of elementary surfaces and curves,
// never a triangulation, which cuts across curved faces), grown by the elements'
// tolerance. False when OCCT cannot give a finite box (an empty or damaged shape).
bool holding_box(const TopoDS_Shape& shape, Vec3& lo, Vec3& hi);

// The shape's faces as trimmed NURBS: faces, then edges no face uses, then vertices
// no edge uses (brep/free_elements.h). Those that cannot be converted are listed in
// Model::failed with the reason. Throws InputError for a null shape or one with
// nothing to measure.
Model model_from_shape(const TopoDS_Shape& shape);

// A triangle mesh of a shape, for pictures of results (the CLI's report): OCCT's
// incremental mesher on a copy, so the measured shape keeps no triangulation.
// Nothing certified is computed from it.
struct Mesh {
  std::vector<Vec3> points;                   // world frame (the faces' locations applied)
  std::vector<std::array<int, 3>> triangles;  // indices into points, outward order
};
// Linear deflection relative to the shape's box diagonal; faces OCCT cannot mesh are skipped.
Mesh tessellate(const TopoDS_Shape& shape, double relative_deflection = 1e-3);

// The common solid of two shapes placed by ma and mb (x' = R x + t), for pictures of an
// interference: OCCT's Boolean common with a fuzzy value, stopped after `seconds`
// (brep/overlap.h), meshed. An empty mesh, and `problem` saying why, when it fails.
struct CommonPiece {
  Mesh mesh;
  double volume = -1;
  std::string problem;
};
CommonPiece common_piece(const TopoDS_Shape& a, const std::array<double, 12>& ma, const TopoDS_Shape& b,
                         const std::array<double, 12>& mb, double fuzzy, double seconds);

}  // namespace clearance::brep
