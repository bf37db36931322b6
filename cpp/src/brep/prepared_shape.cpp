#include "brep/prepared_shape.h"

#include <BRepCheck_Analyzer.hxx>
#include <BRepTools.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <cstdio>
#include <future>
#include <gp_Trsf.hxx>

#include "brep/model_from_shape.h"

namespace clearance::brep {

std::shared_ptr<PreparedShape> prepare_shape(const TopoDS_Shape& shape, const PrepareOptions& options) {
  auto p = std::make_shared<PreparedShape>();
  p->shape = shape;
  // OCCT's validity check only reads the shape, as the conversion does: it runs beside
  // it on a thread of its own (a quarter of AS1's preparation otherwise). A check that
  // fails outright counts as invalid.
  std::future<bool> valid = std::async(std::launch::async, [&shape] {
    try {
      return bool(BRepCheck_Analyzer(shape, false).IsValid());
    } catch (const Standard_Failure&) {
      return false;
    }
  });
  Model model = model_from_shape(shape);
  for (const ElementIssue& f : model.failed)
    p->warnings.push_back(f.element + " could not be converted and is left out (" + f.reason +
                          "); the distance is certified above its box only");
  for (const Face& f : model.faces)
    if (f.approximated) {
      char line[240];
      std::snprintf(line, sizeof line,
                    "%s (%s) has no exact NURBS form: it is approximated within %.2g (measured on dense samples, "
                    "not proven), and the bounds are widened by that much",
                    element_name(f).c_str(), f.surface_type.c_str(), f.allowance);
      p->warnings.push_back(line);
    }
  for (const Face& f : model.faces)
    if (std::any_of(f.loops.begin(), f.loops.end(), [](const TrimLoop& l) { return !l.proven; }))
      p->warnings.push_back(element_name(f) + " has a trim curve (an offset curve) whose distance from its polyline is "
                                              "measured on samples, not proven");
  if (!valid.get())
    p->warnings.push_back("the shape fails OCCT's validity check (BRepCheck); the distance is that of its faces as given");
  TopExp::MapShapes(shape, TopAbs_FACE, p->faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, p->edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, p->vertices);
  p->uv_bounds.resize(p->faces.Extent());
  for (int i = 1; i <= p->faces.Extent(); ++i) {
    std::array<double, 4>& b = p->uv_bounds[i - 1];
    BRepTools::UVBounds(TopoDS::Face(p->faces(i)), b[0], b[1], b[2], b[3]);
  }
  TopTools_IndexedMapOfShape in_solids, edges_in_faces, vertices_in_edges;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) TopExp::MapShapes(e.Current(), TopAbs_FACE, in_solids);
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) TopExp::MapShapes(e.Current(), TopAbs_EDGE, edges_in_faces);
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next()) TopExp::MapShapes(e.Current(), TopAbs_VERTEX, vertices_in_edges);
  p->has_solid = TopExp_Explorer(shape, TopAbs_SOLID).More();
  p->faces_bound_solids = p->has_solid && in_solids.Extent() == p->faces.Extent() &&
                          edges_in_faces.Extent() == p->edges.Extent() && vertices_in_edges.Extent() == p->vertices.Extent();
  p->body = prepare(std::move(model), options);
  return p;
}

TopoDS_Shape placed_shape(const TopoDS_Shape& shape, const std::array<double, 12>& m) {
  gp_Trsf t;
  t.SetValues(m[0], m[1], m[2], m[9], m[3], m[4], m[5], m[10], m[6], m[7], m[8], m[11]);
  return shape.Moved(TopLoc_Location(t));
}

TopoDS_Shape placed_shape(const PreparedShape& p) { return placed_shape(p.shape, placement_of(*p.body)); }

}  // namespace clearance::brep
