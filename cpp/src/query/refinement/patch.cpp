#include "query/refinement/patch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "query/bounds/continuum.h"
#include "compute/motion.h"

namespace clearance {

Vec3 placed_point(const Body& b, int fi, double s, double t) {
  return place(b.placement(), evaluate(b.model().faces[fi].surface, s, t));
}

bool clip_patch(const Body& body, Patch& p) {
  if (p.inside || p.face < 0) return true;
  p.clip = std::make_shared<const TrimClip>(clip_to_trims(body.trims().index[p.face], p.rect, p.corner));
  return !p.clip->empty();
}

void append_record(const Patch& p, compute::PatchSet& set) {
  compute::PatchRecord r{};
  for (int i = 0; i < 4; ++i) {
    r.corner[3 * i] = p.corner[i].x; r.corner[3 * i + 1] = p.corner[i].y; r.corner[3 * i + 2] = p.corner[i].z;
  }
  Vec3 lo = p.corner[0], hi = p.corner[0];  // the corners' box grown by K holds the patch
  for (const Vec3& c : p.corner) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = max(hi, c);
  }
  const Vec3 e{p.k, p.k, p.k};
  lo = lo - e;
  hi = hi + e;
  r.lo[0] = lo.x; r.lo[1] = lo.y; r.lo[2] = lo.z;
  r.hi[0] = hi.x; r.hi[1] = hi.y; r.hi[2] = hi.z;
  r.k = p.k;
  r.k_axis[0] = p.k_axis.x; r.k_axis[1] = p.k_axis.y; r.k_axis[2] = p.k_axis.z;
  r.face = p.face;
  r.has_frame = p.frame != nullptr;
  r.clipped = p.clip != nullptr;
  r.radius = p.clip ? p.clip->radius : 0.0;
  r.piece0 = int(set.ends.size());
  r.point0 = int(set.points.size() / 3);
  auto add = [&](const Vec3& v) { set.points.insert(set.points.end(), {v.x, v.y, v.z}); };
  if (p.clip) {
    for (const Vec3& v : p.clip->points) add(v);
    for (int e : p.clip->ends) set.ends.push_back(r.point0 + e);
    r.npieces = int(p.clip->ends.size());
  } else {  // its two triangles, (c0, c1, c3) and (c0, c3, c2)
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 3; ++k) add(p.corner[compute::patch_triangle_corner(i, k)]);
    set.ends.insert(set.ends.end(), {r.point0 + 3, r.point0 + 6});
    r.npieces = 2;
  }
  set.records.push_back(r);
}

std::vector<compute::SurfaceRecord> surface_records(const Body* b) {
  std::vector<compute::SurfaceRecord> out;
  if (b)
    for (const Face& f : b->model().faces) out.push_back(surface_record(f.analytic, b->placement()));
  return out;
}

double patch_surface_floor(const Patch& p, const Analytic& s, const compute::Motion& m, double needed) {
  compute::PatchSet one;
  append_record(p, one);
  const compute::SurfaceRecord surface = surface_record(s, m);
  return compute::patch_surface_floor(one.records.data(), one.ends.data(), one.points.data(), &surface, needed);
}

namespace {

// The kernels' classify_cell for a quarter, from the trim segments filed near it: that
// reads every segment of the face, thousands on a face with many holes or a long
// intersection curve, for each quarter of each split. A segment that meets the
// rectangle grown by the band lies in the index's cells there; with none, the centre
// lies farther than the band from every segment, and the even-odd rule decides alike.
int classify_quarter(const Body& body, int fi, const ParamRect& r) {
  const compute::FaceTable& f = body.tables().faces[fi];
  if (!f.has_trims) return CELL_INSIDE;
  const TrimIndex& trims = body.trims().index[fi];
  const double band = double(f.trim_band), s0 = r.s0 - band, s1 = r.s1 + band, t0 = r.t0 - band, t1 = r.t1 + band;
  bool meets = false;
  trims.each_near(s0, s1, t0, t1, [&](const TrimSegment& g) {
    meets = meets || compute::segment_meets_rect(g.a.x, g.a.y, g.b.x, g.b.y, s0, s1, t0, t1);
  });
  if (meets) return CELL_BOUNDARY;
  return trims.inside({0.5 * (r.s0 + r.s1), 0.5 * (r.t0 + r.t1)}) ? CELL_INSIDE : CELL_OUTSIDE;
}


// The bound of a piece of patch p: K from the span pieces it meets (second_derivative_bounds
// cuts knot spans: a leaf over several pieces takes the worst of them, a piece only its
// own), or p's own scaled by `shrink` (eq. 4: K goes with the square of the halved
// sizes), whichever is smaller: both hold.
void piece_deviation(const compute::FaceTable& f, const Body& body, const Patch& p, const ParamRect& r, double shrink,
                     Patch& q) {
  float own[4];
  compute::cell_deviation(f, body.tables().lines.data(), body.tables().span_bounds.data(), r.s0, r.s1, r.t0, r.t1, own);
  q.k = std::min(p.k * shrink, own[3] * kFloatK);
  q.k_axis = {std::min(shrink * p.k_axis.x, own[0] * kFloatK), std::min(shrink * p.k_axis.y, own[1] * kFloatK),
              std::min(shrink * p.k_axis.z, own[2] * kFloatK)};
}

// How p splits: halves along s (ns 2, nt 1), along t, or quarters. A free edge does not
// change along t, a free vertex not at all (brep/free_elements.h): halving those
// directions would only copy the patch. Asked to follow the deviation, a patch whose K
// comes mostly from one direction is halved across it only: an extrusion (or a
// cylinder) bends along its profile and not along its direction, so quartering it
// would halve the patch along a line of equal distance for nothing, and a continuum of
// minima along that line (a shaft beside a flat, two extruded profiles) would double
// its pairs each round. Halves whose K is within 1.5 of the quarters' do it; two such
// halvings leave four pieces with a smaller K than one quartering. Returns what the
// parent's K may be scaled by in its pieces: a quarter's, or a free edge's half's, is a
// quarter of it; a half that keeps one size has only its own.
double split_shape(const Body& body, const Patch& p, bool follow_deviation, int& ns, int& nt) {
  const Face& face = body.model().faces[p.face];
  ns = face.free_vertex ? 1 : 2;
  nt = face.free_vertex || face.free_edge ? 1 : 2;
  const double shrink = ns * nt > 1 ? 0.25 : 1.0;
  if (!follow_deviation || ns * nt < 4 || !(p.k > 0)) return shrink;
  // K's three terms over p's spans (eq. 4: du^2 M_ss, 2 du dv M_st, dv^2 M_tt), scaled
  // for each way of splitting; a piece's own K is at most that, and at most what p's
  // own allows it (a quarter's K / 4, a half's K).
  float m[SPAN_STRIDE];
  const ParamRect& r = p.rect;
  compute::cell_span_bounds(body.tables().faces[p.face], body.tables().lines.data(), body.tables().span_bounds.data(),
                            r.s0, r.s1, r.t0, r.t1, m);
  const double ds = r.s1 - r.s0, dt = r.t1 - r.t0;
  const double ss = ds * ds * m[9], st = 2 * ds * dt * m[10], tt = dt * dt * m[11];
  const double quarters = std::min(0.25 * p.k, (ss + st + tt) / 32 * kFloatK);
  const double halves_s = std::min(p.k, (ss / 4 + st / 2 + tt) / 8 * kFloatK);
  const double halves_t = std::min(p.k, (ss + st / 2 + tt / 4) / 8 * kFloatK);
  if (halves_s <= 1.5 * quarters && halves_s <= halves_t) nt = 1;
  else if (halves_t <= 1.5 * quarters) ns = 1;
  return ns * nt == 4 ? 0.25 : 1.0;
}

}  // namespace

int split_patch(const Body& body, const Patch& p, Patch out[4], bool follow_deviation) {
  int ns, nt;
  const double shrink = split_shape(body, p, follow_deviation, ns, nt);
  const ParamRect& r = p.rect;
  const double sm = 0.5 * (r.s0 + r.s1), tm = 0.5 * (r.t0 + r.t1);
  const double ss[3] = {r.s0, sm, r.s1}, ts[3] = {r.t0, tm, r.t1};
  const int step_s = 2 / ns, step_t = 2 / nt;
  Vec3 g[3][3];
  g[0][0] = p.corner[0];
  g[2][0] = p.corner[1];
  g[0][2] = p.corner[2];
  g[2][2] = p.corner[3];
  for (int i = 0; i < 3; i += step_s)
    for (int j = 0; j < 3; j += step_t)
      if ((i == 1 || j == 1)) g[i][j] = placed_point(body, p.face, ss[i], ts[j]);
  const compute::FaceTable& f = body.tables().faces[p.face];
  int n = 0;
  for (int a = 0; a < 2; a += step_s)
    for (int b = 0; b < 2; b += step_t) {
      Patch q;
      q.face = p.face;
      q.rect = {ss[a], ss[a + step_s], ts[b], ts[b + step_t]};
      q.corner = {g[a][b], g[a + step_s][b], g[a][b + step_t], g[a + step_s][b + step_t]};
      piece_deviation(f, body, p, q.rect, shrink, q);
      q.frame = p.frame;
      q.inside = p.inside;
      if (!q.inside) {
        const int cls = classify_quarter(body, p.face, q.rect);
        if (cls == CELL_OUTSIDE) continue;
        q.inside = cls == CELL_INSIDE;
        if (!clip_patch(body, q)) continue;  // in the trims' band, yet no point of the face
      }
      out[n++] = q;
    }
  return n;
}

}  // namespace clearance
