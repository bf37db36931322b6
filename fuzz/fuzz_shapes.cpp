// Fuzz target: adversarial OCCT shapes through the whole brep path (conversion,
// trims, prepare, query, the witnesses' check). The bytes pick one face:
//  0 an offset of a random B-spline surface (no exact NURBS form),
//  1 / 2 an extrusion / a revolution of a line, circle, ellipse, hyperbola,
//    parabola, B-spline, Bezier or offset curve,
//  3 a plane whose trim has a spike of any width in any sliver of its edge's
//    parameter range (a degree-1 B-spline edge),
//  4 a rational B-spline with uneven weights and its knots scaled by up to 1e5,
//  5 a cylinder, sphere or torus cut at any angle (seams),
// then scale it by 1e-3 .. 1e4, move it up to 1e6 from the origin, and measure a
// point near it. A result must be certified against OCCT's own evaluation: no
// sample of the face (a (u, v) grid inside its trims, points along its edges)
// closer to the point than `lower`, and both witnesses on the shape.
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <Bnd_Box.hxx>
#include <Geom_Line.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Parabola.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "clearance/measure.h"
#include "clearance/errors.h"
#include "prepare/body.h"

#include "bytes.h"
#include "../tests/cpp/spiked_plane.h"

using namespace clearance;

namespace {


Handle(Geom_Curve) curve(Bytes& in) {
  const gp_Ax2 frame(gp_Pnt(in.in(-1, 1), in.in(-1, 1), 0), gp_Dir(0, 0, 1));
  TColgp_Array1OfPnt p(1, 5);
  for (int i = 1; i <= 5; ++i) p(i) = gp_Pnt(2.0 * i, in.in(-2, 2), 0);
  Handle(Geom_Curve) bezier = new Geom_BezierCurve(p);
  switch (in.byte() % 8) {
    case 0: return new Geom_TrimmedCurve(new Geom_Circle(frame, in.in(0.5, 5)), 0, in.in(0.3, 6));
    case 1: return new Geom_TrimmedCurve(new Geom_Ellipse(frame, in.in(3, 6), in.in(0.2, 2.9)), 0, in.in(0.3, 6));
    case 2: return new Geom_TrimmedCurve(new Geom_Hyperbola(frame, in.in(0.5, 4), in.in(0.2, 4)), -in.in(0.1, 2.5), in.in(0.1, 2.5));
    case 3: return new Geom_TrimmedCurve(new Geom_Parabola(frame, in.in(0.2, 3)), -in.in(0.1, 4), in.in(0.1, 4));
    case 4: return bezier;
    case 5: return new Geom_OffsetCurve(bezier, in.in(-1, 1), gp_Dir(0, 0, 1));
    case 6: {
      TColStd_Array1OfReal k(1, 3);
      TColStd_Array1OfInteger m(1, 3);
      k(1) = 0; k(2) = in.in(0.05, 0.95); k(3) = 1; m(1) = 4; m(2) = 1; m(3) = 4;
      return new Geom_BSplineCurve(p, k, m, 3);
    }
    default: return new Geom_TrimmedCurve(new Geom_Line(gp_Pnt(0, 0, 0), gp_Dir(1, in.in(-1, 1), 0)), 0, in.in(1, 8));
  }
}

TopoDS_Shape face(Bytes& in) {
  switch (in.byte() % 6) {
    case 0: {
      TColgp_Array2OfPnt p(1, 4, 1, 4);
      for (int i = 1; i <= 4; ++i)
        for (int j = 1; j <= 4; ++j) p(i, j) = gp_Pnt(i, j, in.in(-1.5, 1.5));
      TColStd_Array1OfReal k(1, 2);
      TColStd_Array1OfInteger m(1, 2);
      k(1) = 0; k(2) = 1; m(1) = m(2) = 4;
      Handle(Geom_BSplineSurface) s = new Geom_BSplineSurface(p, k, k, m, m, 3, 3);
      return BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(s, in.in(-1, 1)), 0, 1, 0, 1, 1e-7).Face();
    }
    case 1: {
      const TopoDS_Edge e = BRepBuilderAPI_MakeEdge(curve(in)).Edge();
      return BRepPrimAPI_MakePrism(e, gp_Vec(in.in(-1, 1), in.in(-1, 1), in.in(1, 6))).Shape();
    }
    case 2: {
      const TopoDS_Edge e = BRepBuilderAPI_MakeEdge(curve(in)).Edge();
      return BRepPrimAPI_MakeRevol(e, gp_Ax1(gp_Pnt(-8, 0, 0), gp_Dir(0, 1, 0)), in.in(0.3, 6)).Shape();
    }
    case 3: {
      const double w = std::pow(10.0, in.in(-6, -1)), span = std::pow(10.0, in.in(-6, -1)), at = in.in(0.1, 0.8);
      return test::spiked_plane(w, in.in(11, 40), at, span);
    }
    case 4: {
      TColgp_Array2OfPnt p(1, 4, 1, 4);
      TColStd_Array2OfReal w(1, 4, 1, 4);
      for (int i = 1; i <= 4; ++i)
        for (int j = 1; j <= 4; ++j) { p(i, j) = gp_Pnt(i, j, in.in(-1, 1)); w(i, j) = std::pow(20.0, in.in(-1, 1)); }
      const double scale = std::pow(10.0, in.in(0, 5));
      TColStd_Array1OfReal k(1, 2), kv(1, 2);
      TColStd_Array1OfInteger m(1, 2);
      k(1) = 0; k(2) = scale; kv(1) = 0; kv(2) = 1; m(1) = m(2) = 4;
      return BRepBuilderAPI_MakeFace(new Geom_BSplineSurface(p, w, k, kv, m, m, 3, 3), 0, scale, 0, 1, 1e-7).Face();
    }
    default: {
      const gp_Ax3 frame(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1));
      const double u0 = in.in(-3, 3), u1 = u0 + in.in(0.2, 2 * M_PI);
      switch (in.byte() % 3) {
        case 0: return BRepBuilderAPI_MakeFace(new Geom_CylindricalSurface(frame, 2), u0, u1, 0, 4, 1e-7).Face();
        case 1: return BRepBuilderAPI_MakeFace(new Geom_SphericalSurface(frame, 2), u0, u1, -1.2, 1.3, 1e-7).Face();
        default: return BRepBuilderAPI_MakeFace(new Geom_ToroidalSurface(frame, 4, 1), u0, u1, 0, 5, 1e-7).Face();
      }
    }
  }
}

// The closest sample of the shape's faces and edges to q, by OCCT's own evaluation.
double sampled_distance(const TopoDS_Shape& s, const gp_Pnt& q) {
  double best = INFINITY;
  for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face f = TopoDS::Face(e.Current());
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, u0, u1, v0, v1);
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(f);
    BRepTopAdaptor_FClass2d inside(f, 1e-9);
    constexpr int n = 24;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const gp_Pnt2d uv(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n);
        if (inside.Perform(uv) == TopAbs_OUT) continue;
        best = std::min(best, surface->Value(uv.X(), uv.Y()).Distance(q));
      }
  }
  for (TopExp_Explorer e(s, TopAbs_EDGE); e.More(); e.Next()) {
    if (BRep_Tool::Degenerated(TopoDS::Edge(e.Current()))) continue;
    const BRepAdaptor_Curve c(TopoDS::Edge(e.Current()));
    for (int k = 0; k <= 400; ++k)
      best = std::min(best, c.Value(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * k / 400).Distance(q));
  }
  return best;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in{data, size};
  TopoDS_Shape shape;
  gp_Pnt q;
  try {
    shape = face(in);
    gp_Trsf scale, move;
    scale.SetScale(gp_Pnt(0, 0, 0), std::pow(10.0, in.in(-3, 4)));
    const double far = in.byte() % 2 ? 1e6 : 0;
    move.SetTranslation(gp_Vec(far * in.in(-1, 1), far * in.in(-1, 1), far * in.in(-1, 1)));
    shape = BRepBuilderAPI_Transform(shape, move * scale, true).Shape();
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    const double g = 0.2;
    q = gp_Pnt(x0 - g * (x1 - x0) + (1 + 2 * g) * (x1 - x0) * in.unit(), y0 - g * (y1 - y0) + (1 + 2 * g) * (y1 - y0) * in.unit(),
               z0 - g * (z1 - z0) + (1 + 2 * g) * (z1 - z0) * in.unit());
  } catch (const Standard_Failure&) {
    return 0;  // OCCT would not build it: not an input of ours
  }
  try {
    PrepareOptions o;
    o.device = "cpu";
    const auto prepared = brep::prepare_shape(shape, o);
    DistanceRequest req;
    req.max_pairs = 20000;
    req.time_limit = 2;
    const brep::Measurement m = brep::measure(Vec3{q.X(), q.Y(), q.Z()}, *prepared, req);
    const DistanceResult& r = m.distance;
    const double size = prepared->body->model().size;
    const double slack = 1e-12 * (size + std::fabs(q.X()) + std::fabs(q.Y()) + std::fabs(q.Z())) + 1e-9 * r.upper;
    const double sampled = sampled_distance(shape, q);
    const bool ordered = r.lower >= 0 && r.lower <= r.upper + slack, below = r.lower <= sampled + slack;
    // Witnesses of the model within a few tolerances of the shape (or an approximation's
    // allowance) before they were moved onto it.
    const bool near = m.check.offset[1] <= std::max(10 * r.tolerance, prepared->body->allowance()) + slack;
    if (!(ordered && below && near)) {
      std::fprintf(stderr, "certificate broken: [%.17g, %.17g] tolerance %.3g sampled %.17g witness offset %.3g (%s, %s)\n",
                   r.lower, r.upper, r.tolerance, sampled, m.check.offset[1], r.stop_reason().c_str(),
                   prepared->body->model().faces[0].surface_type.c_str());
      std::abort();
    }
  } catch (const InputError&) {
    // refused, and said why
  }
  return 0;
}
