#include "brep/model_from_shape.h"

#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <cmath>

#include "brep/surface_to_nurbs.h"
#include "brep/trim_polylines.h"
#include "clearance/errors.h"

namespace clearance::brep {

namespace {

Face convert_face(const TopoDS_Face& f, int id, const TopTools_IndexedMapOfShape& edges,
                  const TopTools_IndexedMapOfShape& vertices, double size) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(f);
  if (surface.IsNull()) throw InputError("face has no surface");
  Face face;
  face.id = id;
  face.surface_type = surface_type_name(surface);
  face.reversed = f.Orientation() == TopAbs_REVERSED;
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  ConvertedSurface c = surface_to_nurbs(surface, u0, u1, v0, v1, kMapTolerance * size);
  face.surface = std::move(c.nurbs);
  face.param_map = std::move(c.map);
  face.conversion_deviation = c.deviation;
  const double diag = std::hypot(face.surface.u_max() - face.surface.u_min(),
                                 face.surface.v_max() - face.surface.v_min());
  build_trims(f, edges, vertices, kTrimTolerance * diag, face);
  return face;
}

}  // namespace

Model model_from_shape(const TopoDS_Shape& shape) {
  if (shape.IsNull()) throw InputError("the shape is empty (null)");
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  if (faces.Extent() == 0) throw InputError("the shape has no faces");

  Model model;
  model.face_count = faces.Extent();
  model.edge_count = edges.Extent();
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  model.size = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
  if (!std::isfinite(model.size)) throw InputError("the shape's bounding box is not finite (NaN or infinite coordinates)");
  const double scale = model.size > 0 ? model.size : 1.0;

  for (int i = 1; i <= faces.Extent(); ++i) {
    try {
      model.faces.push_back(convert_face(TopoDS::Face(faces(i)), i, edges, vertices, scale));
    } catch (const Standard_Failure& e) {
      model.failed.push_back({i, std::string("OCCT: ") + e.DynamicType()->Name() + ": " + e.GetMessageString()});
    } catch (const std::exception& e) {
      model.failed.push_back({i, e.what()});
    }
  }
  return model;
}

}  // namespace clearance::brep
