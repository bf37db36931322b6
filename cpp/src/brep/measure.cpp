#include "brep/measure.h"

#include "brep/free_elements.h"
#include "query/body.h"

namespace clearance::brep {

Measurement measure(const PreparedShape& a, const PreparedShape& b, const DistanceRequest& request, bool want_volume) {
  Measurement m;
  m.distance = distance(*a.body, *b.body, request);
  exact_edge_parameter(a, m.distance.w1);
  exact_edge_parameter(b, m.distance.w2);
  m.check = check_witnesses(&a, b, m.distance);
  m.classification = classify(&a, b, m.distance, want_volume);
  for (const PreparedShape* s : {&a, &b})
    for (const std::string& x : s->warnings) m.warnings.push_back((s == &a ? "first: " : "second: ") + x);
  return m;
}

Measurement measure(const Vec3& point, const PreparedShape& b, const DistanceRequest& request) {
  Measurement m;
  m.distance = distance(point, *b.body, request);
  exact_edge_parameter(b, m.distance.w2);
  m.check = check_witnesses(nullptr, b, m.distance);
  m.classification = classify(nullptr, b, m.distance, false);
  m.warnings = b.warnings;
  return m;
}

}  // namespace clearance::brep
