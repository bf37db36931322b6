// The solids of a CAD file, each named as an assembly tree names it: the path of
// product names from the file's top product down to the part (STEP, through
// OCCT's XCAF document: "as1/rod-assembly/nut"), with "[k]" after a product that
// a level holds more than once ("nut-bolt-assembly[2]/bolt"). A part whose shape
// holds several solids names them "/SolidN"; a shape without solids (shells,
// faces) is one part. Files without product structure (IGES, BREP) give
// "SolidN", or "" for a single part. Instances of one product are one shape,
// placed apart: a check prepares it once.
#pragma once

#include <TopoDS_Shape.hxx>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace clearance::brep {

struct NamedSolid {
  std::string name;
  TopoDS_Shape shape;                // in its product's own frame
  std::array<double, 12> placement;  // where the file puts it: x' = R x + t, R row-major then t
  int instance_of = 0;               // the first solid that is this one's shape (its own index if none before)
};

std::vector<NamedSolid> read_named_solids_file(const std::string& path);

}  // namespace clearance::brep
