// The grid of one face: which parameter lines to evaluate so that the
// deviation bound K of every cell meets a target (paper eq. 4).
#pragma once

#include <vector>

#include "clearance/model.h"

namespace clearance {

struct GridPlan {
  std::vector<double> us, vs;            // grid parameters, increasing, in our (s, t)
  std::vector<SpanBounds> spans;         // second-derivative bounds per knot span, u-major
  std::vector<double> span_us, span_vs;  // the spans' breakpoints
};

// Cells never straddle a C0 knot (multiplicity >= degree), where the second
// derivative bound does not hold across. Each column and row of the pieces the
// bounds come per (second_derivative_bounds) has a width of its own, halved in the
// direction that dominates K until K <= target under the bounds of the pieces the
// cells cover, or the face reaches max_cells: a tensor grid, fine where the bounds
// are large and coarse elsewhere. Cells are also kept under `max_extent` across (the
// control polygon's length estimates it), so that flat faces, where K is 0,
// still get leaves small enough to prune and to cull their trims.
GridPlan plan_grid(const Face& face, double target, double max_extent, int min_cells, int max_cells);

// The face's parameter box: its trim loops' bounds grown by their deviation,
// within the surface's domain (the whole domain when there are no loops).
void face_domain(const Face& face, double& s0, double& s1, double& t0, double& t1);

}  // namespace clearance
