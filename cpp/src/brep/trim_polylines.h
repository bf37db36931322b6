// A face's wires as closed UV polylines in our (s, t) space, built from the
// pcurves, and its edges as curves on the face.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>

#include "clearance/model.h"

namespace clearance::brep {

// Fills face.loops (outer first) and face.edges. `tolerance` is the largest
// chord deviation allowed in (s, t). Throws InputError for an edge without pcurve.
void build_trims(const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edge_ids,
                 const TopTools_IndexedMapOfShape& vertex_ids,
                 double tolerance, Face& out);

}  // namespace clearance::brep
