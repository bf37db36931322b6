#include "paper_surfaces.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepLib.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom_BSplineSurface.hxx>
#include <ShapeFix_Face.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2d.hxx>
#include <array>
#include <cmath>

namespace clearance::bench {

namespace {

// Clamped uniform knots for n poles of degree 3.
void knots(int n, TColStd_Array1OfReal& k, TColStd_Array1OfInteger& m) {
  const int spans = n - 3;
  k.Resize(1, spans + 1, false);
  m.Resize(1, spans + 1, false);
  for (int i = 0; i <= spans; ++i) {
    k(i + 1) = double(i) / spans;
    m(i + 1) = (i == 0 || i == spans) ? 4 : 1;
  }
}

Handle(Geom_BSplineSurface) wavy(int nu, int nv, double lx, double ly, double z0, double amp, double fu, double fv) {
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  for (int i = 1; i <= nu; ++i)
    for (int j = 1; j <= nv; ++j) {
      const double x = lx * (i - 1) / (nu - 1), y = ly * (j - 1) / (nv - 1);
      poles(i, j) = gp_Pnt(x, y, z0 + amp * std::sin(fu * x) * std::cos(fv * y) + 0.3 * amp * std::sin(2.3 * fv * y));
    }
  TColStd_Array1OfReal ku(1, 2), kv(1, 2);
  TColStd_Array1OfInteger mu(1, 2), mv(1, 2);
  knots(nu, ku, mu);
  knots(nv, kv, mv);
  return new Geom_BSplineSurface(poles, ku, kv, mu, mv, 3, 3);
}

}  // namespace

TopoDS_Shape upper_surface() {
  return BRepBuilderAPI_MakeFace(wavy(199, 33, 100, 30, 6, 1.5, 0.37, 0.41), 1e-9).Face();
}

TopoDS_Shape lower_surface(bool trimmed) {
  Handle(Geom_BSplineSurface) s = wavy(100, 105, 60, 60, 0, 2.0, 0.23, 0.19);
  if (!trimmed) return BRepBuilderAPI_MakeFace(s, 1e-9).Face();
  // Outer boundary: a wavy closed B-spline curve in (u, v); two circular holes.
  const int n = 24;
  TColgp_Array1OfPnt2d poles(1, n + 1);
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * (i % n) / n, r = 0.42 + 0.05 * std::sin(5 * a);
    poles(i + 1) = gp_Pnt2d(0.5 + r * std::cos(a), 0.5 + r * std::sin(a));
  }
  TColStd_Array1OfReal ck(1, n - 1);
  TColStd_Array1OfInteger cm(1, n - 1);
  for (int i = 1; i <= n - 1; ++i) { ck(i) = double(i - 1) / (n - 2); cm(i) = (i == 1 || i == n - 1) ? 4 : 1; }
  Handle(Geom2d_BSplineCurve) outer = new Geom2d_BSplineCurve(poles, ck, cm, 3);
  BRepBuilderAPI_MakeWire wire(BRepBuilderAPI_MakeEdge(outer, s).Edge());
  BRepBuilderAPI_MakeFace face(s, wire.Wire());
  for (const auto& [cx, cy, r] : {std::array<double, 3>{0.35, 0.45, 0.08}, std::array<double, 3>{0.62, 0.58, 0.1}}) {
    Handle(Geom2d_Circle) c = new Geom2d_Circle(gp_Ax2d(gp_Pnt2d(cx, cy), gp_Dir2d(1, 0)), r);
    TopoDS_Wire hole = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(c, s).Edge()).Wire();
    hole.Reverse();
    face.Add(hole);
  }
  TopoDS_Shape f = face.Face();
  BRepLib::BuildCurves3d(f);
  ShapeFix_Face fix(TopoDS::Face(f));
  fix.Perform();
  return fix.Face();
}

std::vector<gp_Trsf> table_positions() {
  std::vector<gp_Trsf> out;
  const double pos[4][5] = {  // dx, dy, dz, rotation about z (deg), tilt about x (deg)
      {-20, 15, 4, 10, 0}, {-30, 5, 2, 35, 8}, {-10, 20, 6, -25, -5}, {-40, 25, 3, 60, 12}};
  for (const auto& p : pos) {
    gp_Trsf rz, rx, t;
    rz.SetRotation(gp_Ax1(gp_Pnt(50, 15, 6), gp_Dir(0, 0, 1)), p[3] * M_PI / 180);
    rx.SetRotation(gp_Ax1(gp_Pnt(50, 15, 6), gp_Dir(1, 0, 0)), p[4] * M_PI / 180);
    t.SetTranslation(gp_Vec(p[0], p[1], p[2]));
    out.push_back(t * rx * rz);
  }
  return out;
}

std::vector<gp_Trsf> sweep_positions(int n) {
  std::vector<gp_Trsf> out;
  for (int i = 0; i < n; ++i) {
    const double f = double(i) / std::max(1, n - 1);
    gp_Trsf r, t;
    r.SetRotation(gp_Ax1(gp_Pnt(50, 15, 6), gp_Dir(0, 0, 1)), (-40 + 80 * f) * M_PI / 180);
    t.SetTranslation(gp_Vec(-45 + 50 * f, 10 + 15 * std::sin(3 * f), 1.5 + 4 * f * (1 - f)));
    out.push_back(t * r);
  }
  return out;
}

}  // namespace clearance::bench
