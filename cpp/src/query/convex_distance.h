// Distance between the convex hulls of two small point sets (the clipped pieces
// of two boundary patches) in time linear in their sizes: GJK (Gilbert, Johnson
// and Keerthi 1988) finds the closest points of the hulls' Minkowski difference;
// the certified lower bound is not GJK's estimate but the gap between the two
// sets' projections on its final direction, which bounds the distance from below
// for any direction, so a GJK that stalls costs tightness, never correctness.
#pragma once

#include <cmath>

#include "clearance/vec.h"

namespace clearance {

struct ConvexGap {
  double lower = 0;  // the projections' gap on the best direction: <= the distance (to rounding)
  double upper = 0;  // the distance of two points of the hulls: >= the distance
};

// a[0..na) and b[0..nb), na, nb >= 1. Stops once upper - lower <= tol, once lower
// reaches `enough` (a caller that prunes above it needs no more), or after a few dozen
// steps: the gap found so far.
ConvexGap convex_gap(const Vec3* a, int na, const Vec3* b, int nb, double tol, double enough = INFINITY);

}  // namespace clearance
