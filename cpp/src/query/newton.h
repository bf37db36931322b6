// Newton polish (Levenberg-Marquardt on the exact surfaces) of a candidate
// closest-point pair, kept inside each face's parameter box. The result is a
// candidate only: the caller verifies both points against the trims.
#pragma once

#include <cmath>

#include "clearance/vec.h"
#include "query/body.h"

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
  double s0 = -INFINITY, s1 = INFINITY, t0 = -INFINITY, t1 = INFINITY;
};

// Improves a and b in place; returns their distance.
double polish_pair(PolishPoint& a, PolishPoint& b, int iterations = 30);

}  // namespace clearance
