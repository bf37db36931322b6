// The grid of a face follows its pieces' bounds: every cell meets the deviation
// target under the bounds of the pieces it covers, no cell straddles a C0 knot, and
// where the bounds are large in one corner only, the grid is fine there, not all over.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "clearance/nurbs.h"
#include "models.h"
#include "prepare/grid_plan.h"

namespace clearance::test {

namespace {

// A biquadratic face with a crease: u knot 0.5 of multiplicity 2 (C0), a sharp bend there.
Face creased() {
  Face f;
  NurbsSurface& s = f.surface;
  s.degree_u = s.degree_v = 2;
  s.count_u = 5, s.count_v = 3;
  s.knots_u = {0, 0, 0, 0.37, 0.37, 1, 1, 1};
  s.knots_v = {0, 0, 0, 1, 1, 1};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) s.poles.push_back({double(i), double(j), i == 2 ? 2.0 : 0.1 * i * j, 1});
  return f;
}

// The largest K (eq. 4) of the plan's cells, each under the bounds of the pieces it meets.
double worst_cell(const GridPlan& plan) {
  double worst = 0;
  for (size_t i = 0; i + 1 < plan.us.size(); ++i)
    for (size_t j = 0; j + 1 < plan.vs.size(); ++j) {
      const double u0 = plan.us[i], u1 = plan.us[i + 1], v0 = plan.vs[j], v1 = plan.vs[j + 1];
      double m1 = 0, m2 = 0, m3 = 0;
      for (const SpanBounds& b : plan.spans)
        if (b.u1 > u0 && b.u0 < u1 && b.v1 > v0 && b.v0 < v1)
          m1 = std::max(m1, b.norm_uu), m2 = std::max(m2, b.norm_uv), m3 = std::max(m3, b.norm_vv);
      const double h = u1 - u0, k = v1 - v0;
      worst = std::max(worst, (h * h * m1 + 2 * h * k * m2 + k * k * m3) / 8);
    }
  return worst;
}

// Cells of one even grid under the largest bounds of all pieces (what a uniform plan needs).
double uniform_cells(const GridPlan& plan, double target) {
  double m1 = 0, m2 = 0, m3 = 0;
  for (const SpanBounds& b : plan.spans) m1 = std::max(m1, b.norm_uu), m2 = std::max(m2, b.norm_uv), m3 = std::max(m3, b.norm_vv);
  double h = 0.25, k = 0.25;
  while ((h * h * m1 + 2 * h * k * m2 + k * k * m3) / 8 > target)
    if (h * h * m1 + h * k * m2 >= k * k * m3 + h * k * m2) h /= 2; else k /= 2;
  return std::ceil(1 / h) * std::ceil(1 / k);
}

}  // namespace

TEST(GridPlan, FineWhereThePiecesAskAndNowhereElse) {
  Face f;
  f.surface = uneven_weights_surface();
  const double target = 0.2, cap = 1 << 22;
  const GridPlan plan = plan_grid(f, target, 0, 4, int(cap));
  const double cells = double(plan.us.size() - 1) * double(plan.vs.size() - 1);
  ASSERT_LT(cells, 0.5 * cap) << "the cap stopped it";
  EXPECT_LE(worst_cell(plan), target * (1 + 1e-12));
  const double uniform = uniform_cells(plan, target);
  EXPECT_LT(cells, 0.25 * uniform) << cells << " cells, an even grid " << uniform;
  for (auto* lines : {&plan.us, &plan.vs}) {
    EXPECT_TRUE(std::is_sorted(lines->begin(), lines->end()));
    EXPECT_EQ(lines->front(), 0.0);
    EXPECT_EQ(lines->back(), 1.0);
  }
}

TEST(GridPlan, NoCellStraddlesACreaseAndEveryCellMeetsTheTarget) {
  const Face f = creased();
  for (double target : {1e-1, 1e-3, 1e-5}) {
    const GridPlan plan = plan_grid(f, target, 0, 4, 1 << 20);
    EXPECT_TRUE(std::binary_search(plan.us.begin(), plan.us.end(), 0.37)) << "target " << target;
    EXPECT_LE(worst_cell(plan), target * (1 + 1e-12)) << "target " << target;
    EXPECT_GE(plan.us.size(), 5u);  // at least min_cells across
    EXPECT_GE(plan.vs.size(), 5u);
  }
}

}  // namespace clearance::test
