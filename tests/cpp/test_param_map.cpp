// The half-angle law reproduces a rational quadratic arc's angle, and both
// laws invert exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "clearance/nurbs.h"
#include "clearance/param_map.h"

namespace clearance::test {

namespace {

// A conic arc over s in [-h, h] as one rational quadratic (end poles P[0], P[2], the
// tangents' meeting point P[1] with weight w), extruded along z as a degree 2x1 surface.
NurbsSurface conic_strip(double h, const Vec3 P[3], double w) {
  NurbsSurface s;
  s.degree_u = 2; s.degree_v = 1; s.count_u = 3; s.count_v = 2;
  s.knots_u = {-h, -h, -h, h, h, h};
  s.knots_v = {0, 0, 1, 1};
  const double W[3] = {1, w, 1};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) s.poles.push_back({W[i] * P[i].x, W[i] * P[i].y, W[i] * j, W[i]});
  s.rational = true;
  return s;
}

}  // namespace

TEST(ParamMap, HalfAngleLawIsTheArcAngle) {
  // A unit circle arc from -a to a as a rational quadratic (weights 1, cos a, 1),
  // embedded as a degree 2x1 surface with knots [-a, a] in s.
  const double a = 1.1;
  const Vec3 P[3] = {{std::cos(a), -std::sin(a), 0}, {1 / std::cos(a), 0, 0}, {std::cos(a), std::sin(a), 0}};
  const NurbsSurface s = conic_strip(a, P, std::cos(a));
  ParamMap1D map{{{-a, a, -a, a, ParamLaw::half_angle}}};
  for (int k = 0; k <= 20; ++k) {
    const double t = -a + 2 * a * k / 20;
    const Vec3 p = evaluate(s, t, 0.5);
    EXPECT_NEAR(std::atan2(p.y, p.x), map.to_original(t), 1e-14);
    EXPECT_NEAR(map.from_original(map.to_original(t)), t, 1e-13);
  }
}

TEST(ParamMap, SpansAreLocatedAndInverted) {
  ParamMap1D map{{{0, 1, 0, 2, ParamLaw::affine}, {1, 3, 2, 2.5, ParamLaw::half_angle}, {3, 4, 2.5, 4, ParamLaw::affine}}};
  for (double s = 0; s <= 4; s += 0.125) EXPECT_NEAR(map.from_original(map.to_original(s)), s, 1e-13) << s;
  EXPECT_NEAR(map.to_original(1.0), 2.0, 1e-14);  // breakpoints map onto breakpoints
  EXPECT_NEAR(map.to_original(3.0), 2.5, 1e-14);
  EXPECT_NEAR(map.to_original(0.5), 1.0, 1e-14);
  EXPECT_EQ(ParamMap1D{}.to_original(0.37), 0.37);  // empty map: identity
}

TEST(ParamMap, HyperbolicLawIsTheHyperbolasParameter) {
  // x = a cosh u, y = b sinh u for u in [-h, h], as OCCT converts it: one rational
  // quadratic arc with weights 1, cosh h, 1 (Convert_HyperbolaToBSplineCurve).
  const double h = 1.3, a = 3, b = 2;
  // The middle pole: where the end tangents meet, (a / cosh h, 0).
  const Vec3 P[3] = {{a * std::cosh(h), -b * std::sinh(h), 0}, {a / std::cosh(h), 0, 0}, {a * std::cosh(h), b * std::sinh(h), 0}};
  const NurbsSurface s = conic_strip(h, P, std::cosh(h));
  ParamMap1D map{{{-h, h, -h, h, ParamLaw::hyperbolic}}};
  for (int k = 0; k <= 20; ++k) {
    const double t = -h + 2 * h * k / 20;
    const Vec3 p = evaluate(s, t, 0.5);
    EXPECT_NEAR(std::asinh(p.y / b), map.to_original(t), 1e-13);
    EXPECT_NEAR(p.x, a * std::cosh(map.to_original(t)), 1e-12);
    EXPECT_NEAR(map.from_original(map.to_original(t)), t, 1e-13);
  }
}

TEST(ParamMap, InverseDerivativeBoundsHold) {
  // |ds/du| and |d2s/du2| of the inverse maps against finite differences, over random intervals.
  const std::vector<ParamMap1D> maps = {
      ParamMap1D{},
      ParamMap1D{{{0, 1, 0, 2, ParamLaw::affine}, {1, 3, 2, 2.5, ParamLaw::half_angle}, {3, 4, 2.5, 4, ParamLaw::affine}}},
      ParamMap1D{{{-1, 1, -1.4, 1.4, ParamLaw::half_angle}, {1, 3, 1.4, 4.2, ParamLaw::half_angle}}},
      ParamMap1D{{{-2, 2, -2.5, 2.5, ParamLaw::hyperbolic}}}};
  for (const ParamMap1D& m : maps) {
    for (int trial = 0; trial < 200; ++trial) {
      const double u0 = -2.4 + 0.02 * trial, u1 = u0 + 0.3 + 0.01 * (trial % 37);
      double d1, d2;
      bool smooth;
      m.inverse_derivative_bounds(u0, u1, d1, d2, smooth);
      const double e = 1e-4;
      for (int k = 1; k < 50; ++k) {
        const double u = u0 + (u1 - u0) * k / 50;
        const double f1 = (m.from_original(u + e) - m.from_original(u - e)) / (2 * e);
        EXPECT_LE(std::fabs(f1), d1 * (1 + 1e-6) + 1e-9);
        if (smooth) {
          const double f2 = (m.from_original(u + e) - 2 * m.from_original(u) + m.from_original(u - e)) / (e * e);
          EXPECT_LE(std::fabs(f2), d2 * (1 + 1e-4) + 1e-4);
        }
      }
    }
  }
}

}  // namespace clearance::test
