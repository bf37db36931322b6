// A triangle mesh of a shape, for pictures of results (the CLI's report): OCCT's
// incremental mesher on a copy, so the measured shape keeps no triangulation.
// Nothing certified is computed from it.
#pragma once

#include <array>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "clearance/vec.h"

namespace clearance::brep {

struct Mesh {
  std::vector<Vec3> points;                 // world frame (the faces' locations applied)
  std::vector<std::array<int, 3>> triangles;  // indices into points, outward order
};

// Linear deflection relative to the shape's box diagonal; faces OCCT cannot mesh are skipped.
Mesh tessellate(const TopoDS_Shape& shape, double relative_deflection = 1e-3);

}  // namespace clearance::brep
