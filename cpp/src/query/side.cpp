#include "query/side.h"

#include <algorithm>
#include <cmath>

#include "clearance/errors.h"
#include "clearance/trims.h"
#include "compute/motion.h"

namespace clearance {

using compute::Box;

std::vector<int> Side::roots() const {
  const FaceTree& t = face_tree();
  return {t.root.begin(), t.root.begin() + t.leaves};
}

Box Side::world_box() const {
  const FaceTree& t = face_tree();
  return t.root.empty() ? compute::empty_box() : t.boxes[t.top()];
}

// --- a body ---

int BodySide::face_of_node(int n) const {
  int lo = 0, hi = int(b_.hierarchy().faces.size()) - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (b_.tables().faces[mid].node <= n) lo = mid; else hi = mid - 1;
  }
  return lo;
}

bool BodySide::rep(int n, Vec3& out, int& face, Vec2& st) const {
  if (!rep_point(n, out)) return false;
  const int g = b_.hierarchy().node_rep[n];
  const auto& gf = b_.tables().grid_first;
  face = int(std::upper_bound(gf.begin(), gf.end(), g) - gf.begin()) - 1;
  const auto& f = b_.tables().faces[face];
  const int li = g - f.grid;
  st = {b_.tables().lines[f.lines_u + li / (f.nv + 1)], b_.tables().lines[f.lines_v + li % (f.nv + 1)]};
  return true;
}

Patch BodySide::leaf_patch(int n) const {
  Patch p;
  p.face = face_of_node(n);
  const auto& f = b_.tables().faces[p.face];
  const int li = n - f.node, c = f.cell + li;
  const CellGeometry g = cell_geometry(b_, p.face, li);
  p.rect = g.rect;
  for (int k = 0; k < 4; ++k) p.corner[k] = place(b_.placement(), g.corner[k]);
  p.k = b_.grid().k[4 * c + 3] * kFloatK;
  p.k_axis = kFloatK * Vec3{b_.grid().k[4 * c], b_.grid().k[4 * c + 1], b_.grid().k[4 * c + 2]};
  p.frame = &b_.placement();
  p.inside = b_.grid().classes[c] == CELL_INSIDE;
  // A boundary cell's pieces, clipped at preparation, placed (an empty clip makes every
  // bound of the patch infinite).
  if (b_.grid().classes[c] == CELL_BOUNDARY && !b_.grid().pieces.first.empty()) {
    auto clip = std::make_shared<TrimClip>();
    const double* q = b_.grid().pieces.points.data();
    for (int k = b_.grid().pieces.first[c]; k < b_.grid().pieces.first[c + 1]; ++k)
      clip->points.push_back(place(b_.placement(), {q[3 * k], q[3 * k + 1], q[3 * k + 2]}));
    clip->ends.assign(b_.grid().piece_ends.begin() + b_.grid().piece_ends_first[c], b_.grid().piece_ends.begin() + b_.grid().piece_ends_first[c + 1]);
    clip->radius = b_.grid().pieces.grow[c];
    p.clip = std::move(clip);
  }
  return p;
}

PlacedDisc BodySide::leaf_disc(int n) const {
  const auto& f = b_.tables().faces[face_of_node(n)];
  const CellDisc& d = b_.hierarchy().discs[f.cell + n - f.node];
  return {place(b_.placement(), {d.m[0], d.m[1], d.m[2]}), unit_normal(d), d.h, d.r, &b_.placement()};
}

int BodySide::corners_on_face(Patch& p) const {
  if (p.corners_on_face >= 0) return p.corners_on_face;
  int bits = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec2 st = p.corner_st(k);
    if (p.inside || on_face(b_.model().faces[p.face], b_.trims().index[p.face], st)) bits |= 1 << k;
  }
  return p.corners_on_face = bits;
}

std::vector<Box> BodySide::left_out_boxes() const {
  std::vector<Box> out;
  // An unknown (infinite) box spans its axes; a known one is grown by a relative hair
  // for the motion's rounding.
  for (const ElementIssue& e : b_.model().failed)
    out.push_back(placed_box(b_.placement(), e.lo, e.hi, [](double x) { return 1e-12 * std::fabs(x); }));
  return out;
}

bool BodySide::has_analytic() const {
  for (const Face& f : b_.model().faces)
    if (f.analytic.kind != Analytic::Kind::none) return true;
  return false;
}

Witness BodySide::witness(int face, Vec2 st, Vec3 point) const {
  Witness w;
  w.face = face;
  w.point = point;
  w.st = st;
  if (face >= 0) {
    w.face_id = b_.model().faces[face].id;
    w.uv = b_.model().faces[face].param_map.to_original(st);
  }
  return w;
}

// A witness on an end sample of one of its face's edges (a trim vertex: a grid corner,
// a snapped point) is that vertex, and one on any edge sample is a point of that edge,
// with its parameter t. On a free edge, every point is the edge's, at t = the map of s;
// on a free vertex, the vertex.
void BodySide::name_element(Witness& w) const {
  if (w.face < 0) return;
  const Face& f = b_.model().faces[w.face];
  // Per direction: the two parameters' ranges may differ by orders of magnitude.
  const NurbsSurface& ns = f.surface;
  const double eps_s = 1e-12 * (std::fabs(w.st.x) + ns.u_max() - ns.u_min());
  const double eps_t = 1e-12 * (std::fabs(w.st.y) + ns.v_max() - ns.v_min());
  if (f.free_vertex) { w.vertex_id = f.free_vertex; return; }
  if (f.free_edge) {
    w.edge_id = f.free_edge;
    w.t = f.param_map.u.to_original(w.st.x);
    w.uv = {};
    for (const EdgeUse& e : f.edges)  // the edge itself: its ends are its vertices
      for (size_t k : {size_t(0), e.st.size() - 1})
        if (k < e.st.size() && k < e.t.size() && std::fabs(w.st.x - e.st[k].x) <= eps_s) {
          w.vertex_id = k ? e.vertex_last : e.vertex_first;
          w.t = e.t[k];
        }
    return;
  }
  for (const EdgeUse& e : f.edges)
    for (size_t k = 0; k < e.st.size(); ++k)
      if (std::fabs(e.st[k].x - w.st.x) <= eps_s && std::fabs(e.st[k].y - w.st.y) <= eps_t) {
        const int v = k == 0 ? e.vertex_first : k + 1 == e.st.size() ? e.vertex_last : 0;
        if (v) { w.vertex_id = v; w.edge_id = e.edge_id; w.t = e.t[k]; return; }
        if (!w.edge_id) { w.edge_id = e.edge_id; w.t = e.t[k]; }
      }
}

// --- a query point ---

PointSide::PointSide(const Vec3& point) : point_(point) {
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
    throw InputError("the query point has a NaN or infinite coordinate");
  Box p;
  const double x[3] = {point.x, point.y, point.z};
  for (int k = 0; k < 3; ++k) { p.lo[k] = compute::round_down(x[k]); p.hi[k] = compute::round_up(x[k]); }
  box_ = {p};
  tree_ = build_face_tree({0}, box_);
}

bool PointSide::rep(int, Vec3& out, int& face, Vec2&) const {
  out = point_;
  face = -1;
  return true;
}

Patch PointSide::leaf_patch(int) const {
  Patch p;
  p.corner = {point_, point_, point_, point_};
  p.inside = true;
  return p;
}

Witness PointSide::witness(int, Vec2 st, Vec3 point) const {
  Witness w;
  w.point = point;
  w.st = st;
  return w;
}

}  // namespace clearance
