#include "clearance/shape_io.h"

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <cmath>

namespace clearance::brep {

bool holding_box(const TopoDS_Shape& shape, Vec3& lo, Vec3& hi) {
  try {
    Bnd_Box box;
    BRepBndLib::Add(shape, box, false);  // geometry, not a mesh; with the elements' tolerance
    if (box.IsVoid()) return false;
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    for (double x : {x0, y0, z0, x1, y1, z1})
      if (!std::isfinite(x)) return false;
    lo = {x0, y0, z0};
    hi = {x1, y1, z1};
    return true;
  } catch (const Standard_Failure&) {
    return false;
  }
}

}  // namespace clearance::brep
