// A query on prepared shapes, start to end: the certified distance of the models
// (clearance/distance.h), the witnesses moved onto the original shapes and
// checked there (brep/witness_check.h), and the class of the pair
// (brep/classify.h), with everything the result cannot vouch for in `warnings`.
#pragma once

#include <string>
#include <vector>

#include "brep/classify.h"
#include "brep/witness_check.h"

namespace clearance::brep {

struct Measurement {
  DistanceResult distance;
  Classification classification;
  WitnessCheck check;
  std::vector<std::string> warnings;  // "first: ..." / "second: ..." for a body pair
  // The shapes' own tolerance at the witnesses (OCCT's, BRep_Tool::Tolerance of the
  // vertex, edge or face each lies on; the larger of the two): how far the shape's
  // edges may lie from its faces there. The certificate is of the faces as given; a
  // requested tolerance below this is finer than the model itself (a warning says so).
  double model_tolerance = 0;
};

Measurement measure(const PreparedShape& a, const PreparedShape& b, const DistanceRequest& request, bool want_volume);
Measurement measure(const Vec3& point, const PreparedShape& b, const DistanceRequest& request);

}  // namespace clearance::brep
