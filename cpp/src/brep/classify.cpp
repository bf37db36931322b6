#include "brep/classify.h"

#include <BRepAlgoAPI_Common.hxx>
#include <TopLoc_Location.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepClass3d_SolidExplorer.hxx>
#include <Geom_Curve.hxx>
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

// Does a shape without solids (a shell, a wire) pass into the solid, not just
// along its boundary? The pieces the two have in common (BRepAlgoAPI_Common
// keeps those on the boundary too) are tested at one inner point each.
bool passes_inside(const TopoDS_Shape& solid, const TopoDS_Shape& other, double tol) {
  BRepAlgoAPI_Common common(solid, other);
  if (!common.IsDone()) return true;  // unknown: never call it contact for sure
  for (TopExp_Explorer e(common.Shape(), TopAbs_FACE); e.More(); e.Next()) {
    gp_Pnt p;
    double u, v;
    if (BRepClass3d_SolidExplorer::FindAPointInTheFace(TopoDS::Face(e.Current()), p, u, v) && inside_solid(solid, p, tol))
      return true;
  }
  for (TopExp_Explorer e(common.Shape(), TopAbs_EDGE); e.More(); e.Next()) {
    double t0, t1;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(e.Current()), t0, t1);
    if (!c.IsNull() && inside_solid(solid, c->Value(0.5 * (t0 + t1)), tol)) return true;
  }
  for (TopExp_Explorer e(common.Shape(), TopAbs_VERTEX); e.More(); e.Next())  // loose vertices too
    if (inside_solid(solid, BRep_Tool::Pnt(TopoDS::Vertex(e.Current())), tol)) return true;
  return false;
}
}  // namespace

namespace {
// Without a solid on either side there is no inside: only clear or contact.
// With one, a part of the other side inside it is containment when apart, and
// interference when touching: two solids share a volume; a shell, wire or loose
// vertex has a point strictly inside (passes_inside). A point (a null `a`, the
// point is r.w1) is contained or not.
Classification classify_pair(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume) {
  Classification c;
  const bool touching = r.lower <= r.tolerance;
  const bool solid_a = a && has_solid(a->shape), solid_b = has_solid(b.shape);
  if (!solid_a && !solid_b) {
    c.status = touching ? "contact" : "clear";
    return c;
  }
  const double tol = std::max(r.tolerance, 1e-7);
  const TopoDS_Shape sb = placed_shape(b), sa = a ? placed_shape(*a) : TopoDS_Shape();
  if (!touching) {
    // Apart surfaces: clear, unless one side holds the other, which needs its box inside the other's.
    const compute::Box bb = world_box(*b.body);
    compute::Box ba;
    const Vec3 p = r.w1.point;
    if (a) ba = world_box(*a->body);
    else ba = {{compute::round_down(p.x), compute::round_down(p.y), compute::round_down(p.z)},
               {compute::round_up(p.x), compute::round_up(p.y), compute::round_up(p.z)}};
    const gp_Pnt pa = a ? any_vertex(sa) : gp_Pnt(p.x, p.y, p.z);
    const bool contained = (solid_b && box_within(ba, bb) && inside_solid(sb, pa, tol)) ||
                           (solid_a && box_within(bb, ba) && inside_solid(sa, any_vertex(sb), tol));
    c.status = contained ? "containment" : "clear";
    if (contained && want_volume && solid_a && solid_b) c.overlap_volume = common_volume(sa, sb);
    return c;
  }
  if (!a) {  // a point on a solid's boundary
    c.status = "contact";
    return c;
  }
  if (solid_a && solid_b) {
    const double scale = std::max(a->body->model.size, b.body->model.size);
    const double v = common_volume(sa, sb);
    c.status = v > tol * scale * scale ? "interference" : "contact";
    if (want_volume) c.overlap_volume = std::max(v, 0.0);
    return c;
  }
  // A shell or a wire against a solid: does some of it lie inside?
  c.status = passes_inside(solid_a ? sa : sb, solid_a ? sb : sa, tol) ? "interference" : "contact";
  return c;
}

}  // namespace

Classification classify(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume) {
  Classification c = classify_pair(a, b, r, want_volume);
  // A query that stopped early with lower <= tolerance < upper has not shown
  // that the two touch: nothing of one inside the other, and no gap proven.
  if (c.status == "contact" && !r.tolerance_reached && r.upper > r.tolerance) c.status = "undetermined";
  return c;
}

}  // namespace clearance::brep
