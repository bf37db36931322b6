#include "clearance/measure.h"

#include <BRep_Tool.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cstdio>

#include "brep/classify.h"
#include "brep/free_elements.h"
#include "brep/witness_check.h"

namespace clearance::brep {

namespace {

// OCCT's tolerance of the element the witness lies on: its vertex, else its edge, else its face.
double element_tolerance(const PreparedShape& s, const Witness& w) {
  if (w.vertex_id && w.vertex_id <= s.vertices.Extent()) return BRep_Tool::Tolerance(TopoDS::Vertex(s.vertices(w.vertex_id)));
  if (w.edge_id && w.edge_id <= s.edges.Extent()) return BRep_Tool::Tolerance(TopoDS::Edge(s.edges(w.edge_id)));
  if (w.face_id && w.face_id <= s.faces.Extent()) return BRep_Tool::Tolerance(TopoDS::Face(s.faces(w.face_id)));
  return 0;
}

void note_model_tolerance(const PreparedShape* a, const PreparedShape& b, Measurement& m) {
  m.model_tolerance = std::max(a ? element_tolerance(*a, m.distance.w1) : 0.0, element_tolerance(b, m.distance.w2));
  if (m.distance.tolerance < m.model_tolerance) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "the shapes' own tolerance at the closest points (%.3g, OCCT's edge and vertex tolerances) exceeds "
                  "the tolerance asked for (%.3g): the interval is certified for the faces as given; the model's edges "
                  "may lie that far from them",
                  m.model_tolerance, m.distance.tolerance);
    m.warnings.push_back({Warning::About::pair, line});
  }
}

}  // namespace

Measurement measure(const PreparedShape& a, const PreparedShape& b, const DistanceRequest& request, bool want_volume,
                    const Vec3* depth_direction) {
  Measurement m;
  m.distance = distance(*a.body, *b.body, request);
  exact_edge_parameter(a, m.distance.w1);
  exact_edge_parameter(b, m.distance.w2);
  m.check = check_witnesses(&a, b, m.distance);
  m.classification = classify(&a, b, m.distance, want_volume, request.time_limit > 0 ? request.time_limit : 30);
  for (const std::string& x : a.warnings) m.warnings.push_back({Warning::About::first, x});
  for (const std::string& x : b.warnings) m.warnings.push_back({Warning::About::second, x});
  note_model_tolerance(&a, b, m);
  if (depth_direction && m.classification.status == ContactStatus::interference && a.faces_bound_solids && b.faces_bound_solids)
    m.depth = translation_depth(*a.body, true, *b.body, true, request, *depth_direction);
  return m;
}

Measurement measure(const Vec3& point, const PreparedShape& b, const DistanceRequest& request) {
  Measurement m;
  m.distance = distance(point, *b.body, request);
  exact_edge_parameter(b, m.distance.w2);
  m.check = check_witnesses(nullptr, b, m.distance);
  m.classification = classify(nullptr, b, m.distance, false);
  for (const std::string& x : b.warnings) m.warnings.push_back({Warning::About::pair, x});
  note_model_tolerance(nullptr, b, m);
  return m;
}

}  // namespace clearance::brep
