// Newton polish (Levenberg-Marquardt on the exact surfaces) of a candidate
// closest-point pair, kept inside each face's parameter box. The result is a
// candidate only: the caller verifies both points against the trims.
#pragma once

#include "clearance/vec.h"
#include "query/body.h"

namespace clearance {

struct PolishPoint {
  const Body* body = nullptr;  // nullptr: a fixed query point
  int face = -1;
  Vec2 st;
  Vec3 point;                  // placed
  double t = 0;
};

// Improves a and b in place; returns their distance.
double polish_pair(PolishPoint& a, PolishPoint& b, int iterations = 30);

}  // namespace clearance
