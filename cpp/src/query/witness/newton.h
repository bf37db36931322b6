// Newton polish (Levenberg-Marquardt on the exact surfaces) of a candidate
// closest-point pair, kept inside each face's parameter box (polish_pair: a
// candidate only, the caller verifies both points against the trims), and the same
// kept on both faces (polish_on_faces: the witness search of the queries).
#pragma once

#include <cmath>

#include "clearance/vec.h"
#include "model/param_rect.h"
#include "prepare/body.h"

namespace clearance {

struct PolishPoint {
  const Body* body = nullptr;  // nullptr: a fixed query point
  int face = -1;
  Vec2 st;
  Vec3 point;                  // placed
  double t = 0;
  // Where Newton may go, within the face's trim box: a patch pair's polish stays near its
  // patches (from their centres, the whole face's box lets it run off to a far critical
  // point of the face, a seam or a domain edge, where the local minimum lies elsewhere).
  ParamRect region{-INFINITY, INFINITY, -INFINITY, INFINITY};
};

// Improves a and b in place; returns their distance.
double polish_pair(PolishPoint& a, PolishPoint& b, int iterations = 30);

// polish_pair, then both points kept on their faces: a point that left its face's trims
// goes onto the face's boundary, to the point nearest the other's, walking the trim
// polygon from the nearest segment while the distance falls (along straight pcurves,
// whose every point is the edge's, by golden section; at the polyline's vertices,
// samples of the exact pcurve, elsewhere). Then each side in turn is polished
// against the other held fixed, or walked along its boundary where that leaves its face:
// a few turns find the closest points of an edge and a face, or of two edges. A point
// left a rounding's distance from a straight segment's end takes the end (the edge's
// sample, so the witness is named). True when both end on their faces (a query point
// always is); d is then their distance.
bool polish_on_faces(PolishPoint& a, PolishPoint& b, double& d);

}  // namespace clearance
