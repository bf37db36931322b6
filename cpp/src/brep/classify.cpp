#include "brep/classify.h"

#include <BRepAlgoAPI_Common.hxx>
#include <TopLoc_Location.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Trsf.hxx>

#include "query/body.h"

namespace clearance::brep {

namespace {

bool has_solid(const TopoDS_Shape& s) { return TopExp_Explorer(s, TopAbs_SOLID).More(); }

// Is point p strictly inside some solid of s (ON counts as not inside)?
bool inside_solid(const TopoDS_Shape& s, const gp_Pnt& p, double tol) {
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) {
    BRepClass3d_SolidClassifier c(e.Current(), p, tol);
    if (c.State() == TopAbs_IN) return true;
  }
  return false;
}

gp_Pnt any_vertex(const TopoDS_Shape& s) {
  TopExp_Explorer e(s, TopAbs_VERTEX);
  return e.More() ? BRep_Tool::Pnt(TopoDS::Vertex(e.Current())) : gp_Pnt();
}

double common_volume(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Common common(a, b);
  if (!common.IsDone()) return -1;
  GProp_GProps props;
  BRepGProp::VolumeProperties(common.Shape(), props);
  return props.Mass();
}

}  // namespace

TopoDS_Shape placed_shape(const PreparedShape& p) {
  const auto& m = p.body->placement;
  gp_Trsf t;
  t.SetValues(m[0], m[1], m[2], m[9], m[3], m[4], m[5], m[10], m[6], m[7], m[8], m[11]);
  return p.shape.Moved(TopLoc_Location(t));  // a location, not a copy: placements are rigid
}

namespace {
// The world box of a prepared body: the union of its faces' root boxes.
compute::Box world_box(const Body& b) {
  compute::Box box = compute::empty_box();
  for (const FaceGrid& g : b.grids) box = compute::box_union(box, b.placed[g.level_offset.back()]);
  return box;
}

bool box_within(const compute::Box& in, const compute::Box& out) {
  for (int k = 0; k < 3; ++k)
    if (in.lo[k] < out.lo[k] || in.hi[k] > out.hi[k]) return false;
  return true;
}
}  // namespace

Classification classify(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume) {
  Classification c;
  if (!a) {
    c.status = r.lower <= r.tolerance ? "contact" : "clear";
    return c;
  }
  const bool solids = has_solid(a->shape) && has_solid(b.shape);
  if (!solids) {  // surfaces only: no volume to overlap
    c.status = r.lower <= r.tolerance ? "contact" : "clear";
    return c;
  }
  const double tol = std::max(r.tolerance, 1e-7);
  if (r.lower > r.tolerance) {
    // Apart surfaces: clear, unless one solid holds the other, which needs one box inside the other.
    const compute::Box ba = world_box(*a->body), bb = world_box(*b.body);
    if (!box_within(ba, bb) && !box_within(bb, ba)) {
      c.status = "clear";
      return c;
    }
    const TopoDS_Shape sa = placed_shape(*a), sb = placed_shape(b);
    const bool contained = inside_solid(sb, any_vertex(sa), tol) || inside_solid(sa, any_vertex(sb), tol);
    c.status = contained ? "containment" : "clear";
    if (contained && want_volume) c.overlap_volume = common_volume(sa, sb);
    return c;
  }
  // Touching or crossing surfaces: a volume in common means interference.
  const TopoDS_Shape sa = placed_shape(*a), sb = placed_shape(b);
  const double v = common_volume(sa, sb);
  const double scale = std::max(a->body->model.size, b.body->model.size);
  c.status = v > tol * scale * scale ? "interference" : "contact";
  if (want_volume) c.overlap_volume = std::max(v, 0.0);
  return c;
}

}  // namespace clearance::brep
