#include "fits.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>

#include <cmath>

namespace clearance::test {

std::vector<Fit> fits() {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, 0), 20, 20, 10).Shape();
  const gp_Ax2 up(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1));
  std::vector<Fit> out;
  out.push_back({"pin in a hole", BRepAlgoAPI_Cut(block, BRepPrimAPI_MakeCylinder(up, 2.5, 20).Shape()).Shape(),
                 BRepPrimAPI_MakeCylinder(up, 2, 20).Shape(), 0.5});
  out.push_back({"ball in a socket", BRepAlgoAPI_Cut(block, BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 5), 3).Shape()).Shape(),
                 BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 5), 2.75).Shape(), 0.25});
  out.push_back({"plate on a plate", BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, 0), 20, 20, 2).Shape(),
                 BRepPrimAPI_MakeBox(gp_Pnt(-8, -8, 2.3), 16, 16, 2).Shape(), 0.3});
  // Cones with one half angle, the inner one's apex 0.6 up the axis: 0.6 sin(angle) apart.
  const double r0 = 4, r1 = 1, h = 6, angle = std::atan((r0 - r1) / h);
  const gp_Ax2 lifted(gp_Pnt(0, 0, 0.6), gp_Dir(0, 0, 1));
  out.push_back({"cone in a cone", BRepAlgoAPI_Cut(block, BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), r0, r1, h).Shape()).Shape(),
                 BRepPrimAPI_MakeCone(lifted, r0 - 0.6 * std::tan(angle) - 0.6 * std::tan(angle), r1, h - 1.2).Shape(),
                 0.6 * std::sin(angle)});
  out.push_back({"tube in a tube", BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 8, 2).Shape(),
                 BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 8, 1.6).Shape(), 0.4});
  return out;
}

}  // namespace clearance::test
