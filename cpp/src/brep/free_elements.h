// Edges and vertices that no face uses (a wire, a sketch's geometry, a
// compound's loose points) are measured too. Each becomes a Face of the Model
// whose surface does not move along t: S(s, t) = C(s) for an edge's curve,
// S(s, t) = P for a vertex. The query needs nothing else: such a surface's
// deviation bound K is its curve's (the t derivatives vanish), its grid is one
// cell wide along t (the planner sees no length there), and its triangles are
// segments or points, which the triangle distances handle as such.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>

#include "brep/classify.h"
#include "clearance/model.h"

namespace clearance::brep {

// `edge_id`: EdgeN of the shape; `vertices`: the shape's vertex map, for the
// ends' VertexN; `tolerance`: as for surface_to_nurbs. A degenerate edge (a
// point in space) stands as its vertex. Throws InputError or Standard_Failure
// when the edge has no 3D curve or it cannot be converted.
Face free_edge_face(const TopoDS_Edge& edge, int edge_id, const TopTools_IndexedMapOfShape& vertices, double tolerance);

Face free_vertex_face(const TopoDS_Vertex& vertex, int vertex_id);

// A witness on a free edge whose map from s is not exact (ParamMap::exact
// false: the map gave only an estimate) gets its edge parameter t by projection.
void exact_edge_parameter(const PreparedShape& prepared, Witness& w);

}  // namespace clearance::brep
