#include "prepare/moved_boxes.h"

#include <cmath>

#include "compute/cpu/parallel.h"

namespace clearance {

namespace {

// About half a degree: a box grows at most a hundredth of its other sides. At 0.05 the
// looser boxes cost the traversal more than the refit saved (CrankArm turned 0.03 a step).
constexpr double kNearTurn = 0.01;

// The relative motion x -> D x + e from `from` to `to`.
void relative(const compute::Motion& from, const compute::Motion& to, double D[9], double e[3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += to[3 * i + k] * from[3 * j + k];
      D[3 * i + j] = d;
    }
  for (int i = 0; i < 3; ++i)
    e[i] = to[9 + i] - (D[3 * i] * from[9] + D[3 * i + 1] * from[10] + D[3 * i + 2] * from[11]);
}

// A float at most (at least) x: x moved out by more than a float's rounding first, so
// that rounding to nearest cannot come back across it (no branch to mispredict per
// coordinate, where the exact next float needs one).
float down(double x) { return float(x - (std::fabs(x) * 1.2e-7 + 1e-37)); }
float up(double x) { return float(x + (std::fabs(x) * 1.2e-7 + 1e-37)); }

}  // namespace

bool near_placement(const compute::Motion& from, const compute::Motion& to) {
  double D[9], e[3];
  relative(from, to, D, e);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(std::fabs(D[3 * i + j] - (i == j ? 1.0 : 0.0)) <= kNearTurn)) return false;
  return true;
}

void move_boxes(const std::vector<compute::Box>& boxes, const compute::Motion& from, const compute::Motion& to,
                std::vector<compute::Box>& out) {
  double D[9], e[3];
  relative(from, to, D, e);
  const double reach = std::fabs(from[9]) + std::fabs(from[10]) + std::fabs(from[11]) + std::fabs(to[9]) +
                       std::fabs(to[10]) + std::fabs(to[11]);
  out.resize(boxes.size());
  compute::parallel_for(int(boxes.size()), [&](int n) {
    const compute::Box& b = boxes[n];
    compute::Box& m = out[n];
    if (!(b.lo[0] <= b.hi[0])) {  // empty
      m = b;
      return;
    }
    double c[3], h[3], size = reach;
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      c[k] = 0.5 * (double(b.lo[k]) + double(b.hi[k]));
      h[k] = 0.5 * (double(b.hi[k]) - double(b.lo[k]));
      finite = finite && std::isfinite(c[k]) && std::isfinite(h[k]);
      size += std::fabs(c[k]) + h[k];
    }
    // The products' and sums' rounding, and D's own (a few ulps of each entry), on
    // every coordinate the motion touches.
    const double slack = 1e-14 * size;
    for (int i = 0; i < 3; ++i) {
      const double ci = D[3 * i] * c[0] + D[3 * i + 1] * c[1] + D[3 * i + 2] * c[2] + e[i];
      const double hi = std::fabs(D[3 * i]) * h[0] + std::fabs(D[3 * i + 1]) * h[1] + std::fabs(D[3 * i + 2]) * h[2] + slack;
      m.lo[i] = finite ? down(ci - hi) : -INFINITY;
      m.hi[i] = finite ? up(ci + hi) : INFINITY;
    }
  }, 4096);
}

}  // namespace clearance
