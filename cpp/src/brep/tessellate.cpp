#include "clearance/shape_io.h"

#include <BRepBuilderAPI_Copy.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <cmath>


namespace clearance::brep {

Mesh tessellate(const TopoDS_Shape& shape, double relative_deflection) {
  Mesh mesh;
  Vec3 lo, hi;
  if (shape.IsNull() || !holding_box(shape, lo, hi)) return mesh;
  const double diagonal = std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                                    (hi.z - lo.z) * (hi.z - lo.z));
  try {
    // A copy: the mesher stores its triangulation in the shape's faces, which other
    // users of the same shape (OCCT's classifier) would then see.
    const TopoDS_Shape copy = BRepBuilderAPI_Copy(shape, true, false).Shape();
    BRepMesh_IncrementalMesh(copy, std::max(relative_deflection * diagonal, 1e-12), false, 0.3, false);
    for (TopExp_Explorer e(copy, TopAbs_FACE); e.More(); e.Next()) {
      const TopoDS_Face& face = TopoDS::Face(e.Current());
      TopLoc_Location where;
      const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(face, where);
      if (t.IsNull()) continue;
      const gp_Trsf trsf = where.Transformation();
      const int first = int(mesh.points.size());
      for (int i = 1; i <= t->NbNodes(); ++i) {
        const gp_Pnt p = t->Node(i).Transformed(trsf);
        mesh.points.push_back({p.X(), p.Y(), p.Z()});
      }
      const bool reversed = face.Orientation() == TopAbs_REVERSED;
      for (int i = 1; i <= t->NbTriangles(); ++i) {
        int a, b, c;
        t->Triangle(i).Get(a, b, c);
        if (reversed) std::swap(b, c);
        mesh.triangles.push_back({first + a - 1, first + b - 1, first + c - 1});
      }
    }
  } catch (const Standard_Failure&) {
    // A picture with the faces meshed so far: the report still shows the numbers.
  }
  return mesh;
}

}  // namespace clearance::brep
