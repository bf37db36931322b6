// A square plane face (10 x 10) whose top edge is a degree-1 B-spline with a thin
// spike: from (5 + w, 10) up to (5, tip_y) and back to (5 - w, 10), the spike in
// the edge's parameter range [at, at + 2 span]. A feature narrower than any
// sampling step: the C++ tests' generated models and the shapes fuzz target.
#pragma once

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopoDS_Face.hxx>

namespace clearance::test {

inline TopoDS_Face spiked_plane(double w, double tip_y, double at, double span) {
  TColgp_Array1OfPnt sp(1, 5);
  sp(1) = gp_Pnt(10, 10, 0); sp(2) = gp_Pnt(5 + w, 10, 0); sp(3) = gp_Pnt(5, tip_y, 0);
  sp(4) = gp_Pnt(5 - w, 10, 0); sp(5) = gp_Pnt(0, 10, 0);
  TColStd_Array1OfReal k(1, 5);
  TColStd_Array1OfInteger m(1, 5);
  const double knots[5] = {0, at, at + span, at + 2 * span, 1};
  for (int i = 1; i <= 5; ++i) { k(i) = knots[i - 1]; m(i) = i == 1 || i == 5 ? 2 : 1; }
  BRepBuilderAPI_MakeWire wire;
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(10, 0, 0), gp_Pnt(10, 10, 0)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(new Geom_BSplineCurve(sp, k, m, 1)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 10, 0), gp_Pnt(0, 0, 0)).Edge());
  return BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
}

}  // namespace clearance::test
