// Surfaces recognized in NURBS data (model/surface_fit.h): the Bezier form keeps the
// surface, the radial deviation bounds every sample's distance from the cylinder (and
// is tight on exact forms), and the fits find cylinders, circles and planes and nothing
// else.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clearance/nurbs.h"
#include "model/surface_fit.h"
#include "models.h"
#include "nurbs/radial_deviation.h"

namespace clearance::test {

namespace {

// A whole cylinder of radius r about the axis through o along unit w: nine rational
// quadratic arcs' poles around, linear along the axis (0 .. h).
NurbsSurface cylinder(const Vec3& o, const Vec3& w, double r, double h) {
  const Vec3 e1 = unit(cross(w, std::fabs(w.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), e2 = cross(w, e1);
  NurbsSurface s;
  s.degree_u = 2, s.degree_v = 1, s.count_u = 9, s.count_v = 2;
  s.knots_u = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  s.knots_v = {0, 0, h, h};
  s.rational = true;
  const double c[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 2; ++j) {
      const double weight = i % 2 ? std::sqrt(0.5) : 1.0;
      const Vec3 p = o + r * c[i][0] * e1 + r * c[i][1] * e2 + (j * h) * w;
      s.poles.push_back({weight * p.x, weight * p.y, weight * p.z, weight});
    }
  return s;
}

// The largest |distance to the axis - r| over a grid of samples.
double sampled(const NurbsSurface& s, const Vec3& o, const Vec3& w, double r) {
  double worst = 0;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 20; ++j) {
      const Vec3 p = evaluate(s, s.u_min() + (s.u_max() - s.u_min()) * i / 200, s.v_min() + (s.v_max() - s.v_min()) * j / 20);
      const Vec3 d = p - o;
      worst = std::max(worst, std::fabs(norm(d - dot(d, w) * w) - r));
    }
  return worst;
}

}  // namespace

TEST(BezierForm, KeepsTheSurface) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const NurbsSurface s = random_surface(rng, 4, trial % 2);
    const NurbsSurface b = bezier_form(s);
    for (int k = 0; k < 20; ++k) {
      const double u = s.u_min() + (s.u_max() - s.u_min()) * (k + 0.37) / 20, v = s.v_min() + (s.v_max() - s.v_min()) * (k * 7 % 20 + 0.61) / 20;
      EXPECT_LT(norm(evaluate(s, u, v) - evaluate(b, u, v)), 1e-9 * (1 + norm(evaluate(s, u, v)))) << trial;
    }
    // Every interior knot at full multiplicity.
    for (int dir = 0; dir < 2; ++dir) {
      const std::vector<double>& U = dir ? b.knots_v : b.knots_u;
      const int p = dir ? b.degree_v : b.degree_u;
      for (size_t i = p + 1; i + p + 1 < U.size();) {
        size_t m = 0;
        while (i + m < U.size() && U[i + m] == U[i]) ++m;
        EXPECT_GE(int(m), p) << trial;
        i += m;
      }
    }
  }
}

TEST(RadialDeviation, BoundsEverySampleAndIsTightOnACylinder) {
  const Vec3 o{120, -40, 75}, w = unit(Vec3{1, 2, -0.5});
  const NurbsSurface exact = cylinder(o, w, 3, 10);
  EXPECT_LT(radial_deviation(exact, o, w, 3), 1e-12 * 200);
  // The net moved off the cylinder by up to eps: the bound holds every sample, and is
  // of the size of the move, not far beyond it.
  std::mt19937 rng(11);
  for (double eps : {1e-2, 1e-5, 1e-8}) {
    NurbsSurface s = exact;
    std::uniform_real_distribution<double> move(-eps, eps);
    for (Vec4& q : s.poles) q.x += q.w * move(rng), q.y += q.w * move(rng), q.z += q.w * move(rng);
    const double bound = radial_deviation(s, o, w, 3), seen = sampled(s, o, w, 3);
    EXPECT_GE(bound, seen) << eps;
    EXPECT_LT(bound, 100 * eps) << eps;
  }
  // Random surfaces against a random axis: still an upper bound of every sample.
  for (int trial = 0; trial < 30; ++trial) {
    const NurbsSurface s = random_surface(rng, 3, true);
    EXPECT_GE(radial_deviation(s, {1, 2, 3}, unit(Vec3{0.3, -1, 0.2}), 4), sampled(s, {1, 2, 3}, unit(Vec3{0.3, -1, 0.2}), 4)) << trial;
  }
  NurbsSurface bad = exact;
  bad.poles[3].w = -1;
  EXPECT_EQ(radial_deviation(bad, o, w, 3), INFINITY);
  EXPECT_EQ(radial_deviation(exact, o, w, 0), INFINITY);
}

TEST(SurfaceFit, FindsCylindersAndPlanesAndNothingElse) {
  const Vec3 o{-3, 7, 1}, w = unit(Vec3{0.2, -0.1, 1});
  Analytic a;
  ASSERT_TRUE(fit_cylinder(cylinder(o, w, 2.5, 8), a));
  EXPECT_EQ(a.kind, Analytic::Kind::cylinder);
  EXPECT_NEAR(a.radius, 2.5, 1e-12);
  EXPECT_LT(norm(cross(a.axis, w)), 1e-12);
  const Vec3 d = a.origin - o;
  EXPECT_LT(norm(d - dot(d, w) * w), 1e-11);
  EXPECT_LT(a.deviation, 1e-11);
  EXPECT_FALSE(fit_plane(cylinder(o, w, 2.5, 8), a));
  // Off the cylinder by a thousandth of its radius: no longer one.
  NurbsSurface dented = cylinder(o, w, 2.5, 8);
  dented.poles[4].x += 2.5e-3 * dented.poles[4].w;
  EXPECT_FALSE(fit_cylinder(dented, a));
  // A bilinear parallelogram is a plane; a twisted one, or a rational one, is not.
  NurbsSurface plane;
  plane.degree_u = plane.degree_v = 1, plane.count_u = plane.count_v = 2;
  plane.knots_u = plane.knots_v = {0, 0, 1, 1};
  plane.poles = {{0, 0, 1, 1}, {0, 2, 1, 1}, {3, 0, 2, 1}, {3, 2, 2, 1}};
  ASSERT_TRUE(fit_plane(plane, a));
  EXPECT_EQ(a.kind, Analytic::Kind::plane);
  EXPECT_NEAR(std::fabs(dot(a.axis, unit(Vec3{-1, 0, 3}))), 1.0, 1e-12);
  EXPECT_FALSE(fit_cylinder(plane, a));
  NurbsSurface twisted = plane;
  twisted.poles[3].z += 1e-6;
  EXPECT_FALSE(fit_plane(twisted, a));
  // A circle in the plane as a curve (degree_v 0): the cylinder's section; dented, none.
  NurbsSurface circle = cylinder({2, -1, 0}, {0, 0, 1}, 1.5, 1);
  std::vector<Vec4> ring;
  for (int i = 0; i < circle.count_u; ++i) ring.push_back(circle.pole(i, 0));
  circle.degree_v = 0, circle.count_v = 1, circle.knots_v = {0, 1};
  circle.poles = ring;
  Vec3 c;
  double deviation = 1;
  ASSERT_TRUE(fit_circle(circle, c, deviation));
  EXPECT_NEAR(c.x, 2, 1e-12);
  EXPECT_NEAR(c.y, -1, 1e-12);
  EXPECT_NEAR(c.z, 1.5, 1e-12);
  EXPECT_LT(deviation, 1e-12);
  circle.poles[3].y += 1e-6 * circle.poles[3].w;
  EXPECT_FALSE(fit_circle(circle, c, deviation));
  NurbsSurface rational = plane;
  rational.poles[3] = {6, 4, 4, 2};
  rational.rational = true;
  EXPECT_FALSE(fit_plane(rational, a));
}

}  // namespace clearance::test
