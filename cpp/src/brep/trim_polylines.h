// A face's wires as closed UV polylines in our (s, t) space, built from the
// pcurves, and its edges as curves on the face.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>

#include <cmath>

#include "clearance/model.h"

namespace clearance::brep {

// How closely the polylines follow the pcurves: a segment is split until its proven
// deviation is at most `st` in (s, t), and that deviation times the surface's speed
// at the segment (how far it reaches in 3D, estimated) at most `length`. The second
// is what a rim's distance is bounded to; where a surface runs fast per unit of its
// parameters (a hyperbola's sweep) the first alone would leave it coarser than a query's tolerance.
struct TrimTolerance {
  double st = 0;
  double length = INFINITY;
};

// Fills face.loops (outer first) and face.edges, out.surface already set. Throws
// InputError for an edge without pcurve.
void build_trims(const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edge_ids,
                 const TopTools_IndexedMapOfShape& vertex_ids,
                 TrimTolerance tolerance, Face& out);

}  // namespace clearance::brep
