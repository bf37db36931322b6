// convex_gap against the exact distance of the same convex pieces (their fans'
// triangle pairs): a lower bound always, and as tight as the tolerance asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "convex_distance.h"
#include "query/bounds/triangle_distance.h"
#include "trims/trim_clip.h"

using namespace clearance;

namespace {

// A convex polygon of n vertices (n = 1: a point, 2: a segment) in a random plane.
std::vector<Vec3> random_polygon(std::mt19937& rng, int n, const Vec3& centre, double size) {
  std::uniform_real_distribution<double> u(-1, 1), ang(0, 2 * M_PI);
  Vec3 e1{u(rng), u(rng), u(rng)}, e2{u(rng), u(rng), u(rng)};
  e1 = (1 / norm(e1)) * e1;
  e2 = e2 - dot(e1, e2) * e1;
  e2 = (1 / norm(e2)) * e2;
  std::vector<double> a(n);
  for (double& x : a) x = ang(rng);
  std::sort(a.begin(), a.end());  // points on an ellipse in angle order: convex
  const double rx = size * (0.2 + std::fabs(u(rng))), ry = size * (0.2 + std::fabs(u(rng)));
  std::vector<Vec3> p;
  for (double x : a) p.push_back(centre + (rx * std::cos(x)) * e1 + (ry * std::sin(x)) * e2);
  return p;
}

double exact(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = INFINITY;
  each_fan_triangle(a.data(), int(a.size()), [&](const Vec3* x) {
    each_fan_triangle(b.data(), int(b.size()), [&](const Vec3* y) { d = std::min(d, triangle_triangle_distance(x, y)); });
  });
  return d;
}

}  // namespace

TEST(ConvexGap, BoundsTheDistanceOfRandomPieces) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> count(1, 14);
  int apart = 0, meeting = 0, unsure = 0, stopped_early = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::pow(10.0, u(rng) * 3);               // 1e-3 .. 1e3
    const Vec3 far{1e4 * u(rng), 1e4 * u(rng), 1e4 * u(rng)};      // away from the origin too
    const double gap = scale * (trial % 5 == 0 ? 0.05 : 3) * std::fabs(u(rng));
    const auto a = random_polygon(rng, count(rng), far, scale);
    const auto b = random_polygon(rng, count(rng), far + Vec3{gap, gap * u(rng), 0}, scale);
    const double d = exact(a, b);
    const double tol = 1e-11 * (scale + 1e4);
    const ConvexGap g = convex_gap(a.data(), int(a.size()), b.data(), int(b.size()), tol);
    const double rounding = 1e-13 * (scale + 3e4);
    ASSERT_LE(g.lower, d + rounding) << "trial " << trial;
    ASSERT_GE(g.upper, d - rounding) << "trial " << trial;
    // Tight where it says so (upper - lower <= tol): within the tolerance of the exact
    // distance. Where it does not, the caller falls back to the exact pieces.
    // A meeting found by GJK holds to the rounding of the points' differences.
    if (g.upper == 0) EXPECT_LE(d, 1e-9 * (scale + 1e4)) << "trial " << trial << ": met, yet " << d << " apart";
    else if (g.upper - g.lower <= tol) EXPECT_LE(d - g.lower, tol + rounding) << "trial " << trial << ": lower " << g.lower << ", exact " << d;
    else ++unsure;
    (d > 0 ? apart : meeting)++;
    // Stopped early at `enough` (a caller pruning above it): still a lower bound, and it
    // either reached `enough` or is the converged answer's.
    const double enough = d * (0.5 + 0.5 * std::fabs(u(rng)));
    const ConvexGap e = convex_gap(a.data(), int(a.size()), b.data(), int(b.size()), tol, enough);
    ASSERT_LE(e.lower, d + rounding) << "trial " << trial;
    ASSERT_GE(e.upper, d - rounding) << "trial " << trial;
    EXPECT_TRUE(e.lower >= enough || (e.lower == g.lower && e.upper == g.upper)) << "trial " << trial;
    if (d > 0 && e.lower >= enough && e.upper - e.lower > tol) ++stopped_early;
  }
  EXPECT_GT(stopped_early, 1000) << "the early stop should spare steps";
  EXPECT_GT(apart, 10000);
  EXPECT_GT(meeting, 500);
  EXPECT_LT(unsure, 100) << "GJK should settle almost every pair";  // each costs the exact fallback
}

TEST(ConvexGap, DegeneratePieces) {
  const Vec3 p{1, 2, 3}, q{1, 2, 5};
  EXPECT_EQ(convex_gap(&p, 1, &p, 1, 0).lower, 0.0);            // one point twice
  EXPECT_NEAR(convex_gap(&p, 1, &q, 1, 0).lower, 2.0, 1e-15);   // two points
  const Vec3 s[2] = {{0, 0, 0}, {2, 0, 0}}, t[2] = {{1, -1, 1}, {1, 1, 1}};
  EXPECT_NEAR(convex_gap(s, 2, t, 2, 0).lower, 1.0, 1e-15);     // crossed segments, 1 apart
  const Vec3 tri[3] = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}}, pin[2] = {{1, 1, -1}, {1, 1, 1}};
  EXPECT_EQ(convex_gap(tri, 3, pin, 2, 0).lower, 0.0);          // a segment through a triangle
  const Vec3 same[3] = {tri[0], tri[1], tri[2]};
  EXPECT_EQ(convex_gap(tri, 3, same, 3, 0).lower, 0.0);         // coplanar, overlapping
  const Vec3 beside[3] = {{5, 0, 0}, {9, 0, 0}, {5, 4, 0}};
  EXPECT_NEAR(convex_gap(tri, 3, beside, 3, 0).lower, 1.0, 1e-14);  // coplanar, apart
}
