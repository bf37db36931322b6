// Our NurbsSurface rebuilt as OCCT's Geom_BSplineSurface: the oracle for the evaluator.
#pragma once

#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <vector>

#include "clearance/nurbs.h"

namespace clearance::test {

inline void compress_knots(const std::vector<double>& flat, std::vector<double>& k, std::vector<int>& m) {
  for (double x : flat) {
    if (!k.empty() && k.back() == x) ++m.back();
    else { k.push_back(x); m.push_back(1); }
  }
}

inline Handle(Geom_BSplineSurface) to_occt(const NurbsSurface& s) {
  TColgp_Array2OfPnt poles(1, s.count_u, 1, s.count_v);
  TColStd_Array2OfReal weights(1, s.count_u, 1, s.count_v);
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) {
      const Vec4& P = s.pole(i, j);
      poles(i + 1, j + 1) = gp_Pnt(P.x / P.w, P.y / P.w, P.z / P.w);
      weights(i + 1, j + 1) = P.w;
    }
  std::vector<double> ku, kv;
  std::vector<int> mu, mv;
  compress_knots(s.knots_u, ku, mu);
  compress_knots(s.knots_v, kv, mv);
  TColStd_Array1OfReal aku(1, int(ku.size())), akv(1, int(kv.size()));
  TColStd_Array1OfInteger amu(1, int(mu.size())), amv(1, int(mv.size()));
  for (size_t i = 0; i < ku.size(); ++i) { aku(int(i) + 1) = ku[i]; amu(int(i) + 1) = mu[i]; }
  for (size_t i = 0; i < kv.size(); ++i) { akv(int(i) + 1) = kv[i]; amv(int(i) + 1) = mv[i]; }
  return new Geom_BSplineSurface(poles, weights, aku, akv, amu, amv, s.degree_u, s.degree_v);
}

inline double gap(const Vec3& a, const gp_XYZ& b) { return std::hypot(a.x - b.X(), a.y - b.Y(), a.z - b.Z()); }

}  // namespace clearance::test
