// The evaluator against OCCT's Geom_BSplineSurface::D2 on random surfaces of
// degree 1..7 with knot multiplicities, rational and not.
#include <gtest/gtest.h>

#include "models.h"
#include "occt_oracle.h"

namespace clearance::test {

TEST(NurbsEval, PointAndDerivativesMatchOcct) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int n = 0; n < 300; ++n) {
    const NurbsSurface s = random_surface(rng, 7, n % 2 == 1);
    ASSERT_EQ(validate(s), "");
    const Handle(Geom_BSplineSurface) o = to_occt(s);
    std::uniform_real_distribution<double> ru(s.u_min(), s.u_max()), rv(s.v_min(), s.v_max());
    for (int k = 0; k < 20; ++k) {
      // Random points, knot values and the domain corners (span lookup at the ends).
      double u = ru(rng), v = rv(rng);
      if (k == 0) { u = s.u_min(); v = s.v_min(); }
      if (k == 1) { u = s.u_max(); v = s.v_max(); }
      if (k == 2) { u = s.knots_u[s.count_u / 2 + 1]; v = s.knots_v[s.count_v / 2 + 1]; }
      gp_Pnt P;
      gp_Vec Du, Dv, Duu, Dvv, Duv;
      o->D2(u, v, P, Du, Dv, Duu, Dvv, Duv);
      const SurfaceDerivatives d = evaluate_derivatives(s, u, v);
      // Relative to the magnitude of each quantity: derivatives of rational
      // surfaces with weights 0.1..10 reach 1e6.
      auto tol = [](const gp_XYZ& x) { return 1e-9 * (1.0 + x.Modulus()); };
      EXPECT_LT(gap(d.p, P.XYZ()), tol(P.XYZ())) << "surface " << n << " at " << u << "," << v;
      EXPECT_LT(gap(evaluate(s, u, v), P.XYZ()), tol(P.XYZ()));
      if (k == 2) continue;  // at a knot of reduced continuity one-sided derivatives may differ
      EXPECT_LT(gap(d.du, Du.XYZ()), tol(Du.XYZ()));
      EXPECT_LT(gap(d.dv, Dv.XYZ()), tol(Dv.XYZ()));
      EXPECT_LT(gap(d.duu, Duu.XYZ()), tol(Duu.XYZ()));
      EXPECT_LT(gap(d.duv, Duv.XYZ()), tol(Duv.XYZ()));
      EXPECT_LT(gap(d.dvv, Dvv.XYZ()), tol(Dvv.XYZ()));
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(NurbsEval, ValidateNamesTheProblem) {
  std::mt19937 rng(3);
  NurbsSurface s = random_surface(rng, 3, true);
  EXPECT_EQ(validate(s), "");
  NurbsSurface bad = s;
  bad.poles[0].w = -1;
  EXPECT_NE(validate(bad).find("weight"), std::string::npos);
  bad = s;
  bad.poles[1].x = NAN;
  EXPECT_NE(validate(bad).find("NaN"), std::string::npos);
  bad = s;
  bad.knots_u.pop_back();
  EXPECT_NE(validate(bad).find("knot"), std::string::npos);
}

}  // namespace clearance::test
