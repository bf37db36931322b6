// Distance between the convex hulls of two small point sets (the clipped pieces of
// two boundary patches) in time linear in their sizes, for the host's callers: the
// function itself (GJK, with a certified lower bound from the projections' gap) is
// the refinement kernel's, kernels/shared/patch_bound.h convex_gap.
#pragma once

#include <cmath>
#include <vector>

#include "clearance/vec.h"
#include "compute/kernel_types.h"

namespace clearance {

using ConvexGap = compute::HullGap;  // lower <= the distance (to rounding) <= upper

// a[0..na) and b[0..nb), na, nb >= 1. Stops once upper - lower <= tol, once lower
// reaches `enough` (a caller that prunes above it needs no more), or after a few dozen
// steps: the gap found so far.
inline ConvexGap convex_gap(const Vec3* a, int na, const Vec3* b, int nb, double tol, double enough = INFINITY) {
  auto flat = [](const Vec3* p, int n) {
    std::vector<double> x;
    for (int i = 0; i < n; ++i) x.insert(x.end(), {p[i].x, p[i].y, p[i].z});
    return x;
  };
  const std::vector<double> fa = flat(a, na), fb = flat(b, nb);
  return compute::convex_gap(fa.data(), na, fb.data(), nb, tol, enough);
}

}  // namespace clearance
