#include "query/patch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "query/continuum.h"
#include "query/convex_distance.h"
#include "query/motion.h"
#include "query/triangle_distance.h"

namespace clearance {

Vec3 placed_point(const Body& b, int fi, double s, double t) {
  return place(b.placement, evaluate(b.model.faces[fi].surface, s, t));
}

void set_box(Patch& p) {
  Vec3 lo = p.corner[0], hi = p.corner[0];
  for (const Vec3& c : p.corner) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = max(hi, c);
  }
  const Vec3 e{p.k, p.k, p.k};
  p.lo = lo - e;
  p.hi = hi + e;
}

// Projections of both patches on direction n (unit): the patch lies within its
// corners' hull grown by K_axis along its body's axes; the gap between the two
// intervals bounds the distance from below (separating axis).
double projected_gap(const Patch& a, const Patch& b, const Vec3& n) {
  auto interval = [&](const Patch& p, double& lo, double& hi) {
    lo = INFINITY;
    hi = -INFINITY;
    for (const Vec3& c : p.corner) { lo = std::min(lo, dot(n, c)); hi = std::max(hi, dot(n, c)); }
    double r = p.k;  // without a frame (a point): k is 0
    if (p.frame) {
      const auto& m = *p.frame;  // world direction of body axis j is column j of R
      r = std::fabs(n.x * m[0] + n.y * m[3] + n.z * m[6]) * p.k_axis.x +
          std::fabs(n.x * m[1] + n.y * m[4] + n.z * m[7]) * p.k_axis.y +
          std::fabs(n.x * m[2] + n.y * m[5] + n.z * m[8]) * p.k_axis.z;
    }
    lo -= r;
    hi += r;
  };
  double alo, ahi, blo, bhi;
  interval(a, alo, ahi);
  interval(b, blo, bhi);
  return std::max({0.0, alo - bhi, blo - ahi});
}

bool clip_patch(const Body& body, Patch& p) {
  if (p.inside || p.face < 0) return true;
  p.clip = std::make_shared<const TrimClip>(clip_to_trims(body.trims[p.face], p.s0, p.s1, p.t0, p.t1, p.corner));
  return !p.clip->empty();
}

double patch_lower_bound(const Patch& a, const Patch& b, double margin, double cutoff, double enough) {
  enough = std::min(enough, cutoff);
  const Vec3 &alo = a.lo, &ahi = a.hi, &blo = b.lo, &bhi = b.hi;
  const Vec3 gap{std::max({0.0, alo.x - bhi.x, blo.x - ahi.x}), std::max({0.0, alo.y - bhi.y, blo.y - ahi.y}),
                 std::max({0.0, alo.z - bhi.z, blo.z - ahi.z})};
  double best = norm(gap);
  // Above the cutoff already: the pair goes, whatever its triangles say.
  if (best - margin > cutoff) return best - margin;
  // Separating axes: the centres' direction first (it parts most pairs of tilted cells,
  // whose boxes overlap), then both bodies' frames (flat faces stay flat there).
  Vec3 ca, cb;
  for (int i = 0; i < 4; ++i) { ca += 0.25 * a.corner[i]; cb += 0.25 * b.corner[i]; }
  Vec3 axes[7];
  int naxes = 0;
  const Vec3 d = cb - ca;
  if (norm(d) > 0) axes[naxes++] = (1.0 / norm(d)) * d;
  for (const compute::Motion* m : {a.frame, b.frame})
    if (m)
      for (int j = 0; j < 3; ++j) axes[naxes++] = {(*m)[j], (*m)[3 + j], (*m)[6 + j]};
  for (int k = 0; k < naxes; ++k) {
    best = std::max(best, projected_gap(a, b, axes[k]));
    if (best - margin > cutoff) return best - margin;
  }
  const double hair = 100 * margin;
  // Triangles (c0, c1, c3) and (c0, c3, c2): the same diagonal as the leaf kernels' interpolant.
  const Vec3 ta[2][3] = {{a.corner[0], a.corner[1], a.corner[3]}, {a.corner[0], a.corner[3], a.corner[2]}};
  const Vec3 tb[2][3] = {{b.corner[0], b.corner[1], b.corner[3]}, {b.corner[0], b.corner[3], b.corner[2]}};
  if (a.clip || b.clip) {
    // Boundary patches: the bound over their pieces inside the trims, straight away.
    // The whole triangles' bound (at most the clips' radius below it) settled 4% of
    // the pairs that reach here on wrenchnut, at four triangle pairs each, while the
    // pieces took 2.6 hull distances a pair.
    if ((a.clip && a.clip->empty()) || (b.clip && b.clip->empty())) return INFINITY;
    // A patch's pieces: its clipped convex polygons, or its two whole triangles. Two
    // pieces' distance from their hulls in linear time (convex_gap), to a hair of the
    // scene's rounding; where that does not converge, from their fans' triangles.
    auto each_piece = [](const Patch& p, const Vec3 (&t)[2][3], const auto& f) {
      if (p.clip) p.clip->each_piece(f);
      else
        for (const auto& x : t) f(x, 3);
    };
    const double ra = a.k + (a.clip ? a.clip->radius : 0), rb = b.k + (b.clip ? b.clip->radius : 0);
    // A piece pair this far apart cannot keep the pair below the cutoff: its gap need
    // not be known closer (most boundary pairs go, after a step or two).
    const double prune_at = cutoff + ra + rb + margin;
    double clipped = INFINITY;
    each_piece(a, ta, [&](const Vec3* x, int nx) {
      each_piece(b, tb, [&](const Vec3* y, int ny) {
        const ConvexGap g = convex_gap(x, nx, y, ny, hair, prune_at);
        if (g.lower >= clipped) return;
        if (g.upper - g.lower <= hair || g.lower >= prune_at) { clipped = g.lower; return; }
        each_fan_triangle(x, nx, [&](const Vec3* tx) {
          each_fan_triangle(y, ny, [&](const Vec3* ty) { clipped = std::min(clipped, triangle_triangle_distance(tx, ty)); });
        });
      });
    });
    return std::max(0.0, std::max(best, clipped - ra - rb) - margin);
  }
  // The hull of a patch's corners holds both its triangles: the hulls' gap (GJK, a
  // fraction of four triangle pairs' cost) bounds them from below. The triangles
  // themselves only where they could still settle the pair: near `enough`, by the
  // patches' K and their twist (how far the quads are from flat, the most the hull
  // strays from the triangles).
  const ConvexGap hull = convex_gap(a.corner.data(), 4, b.corner.data(), 4, hair, cutoff + a.k + b.k + margin);
  best = std::max(best, hull.lower - a.k - b.k);
  if (best - margin >= enough) return best - margin;
  auto twist = [](const Patch& p) { return norm(0.5 * (p.corner[1] + p.corner[2]) - 0.5 * (p.corner[0] + p.corner[3])); };
  if (best + twist(a) + twist(b) + a.k + b.k < enough) return std::max(0.0, best - margin);
  double tri = INFINITY;
  for (const auto& x : ta)
    for (const auto& y : tb) tri = std::min(tri, triangle_triangle_distance(x, y));
  best = std::max(best, tri - a.k - b.k);
  return std::max(0.0, best - margin);
}

double patch_surface_floor(const Patch& p, const Analytic& s, const compute::Motion& m, double needed) {
  if (s.kind == Analytic::Kind::none) return 0.0;
  const double grow = p.k + (p.clip ? p.clip->radius : 0.0);
  // The floor is at most the distance of any point of the pieces (a hair of rounding
  // apart): where one lies within `needed`, the floor cannot pass it.
  if (needed > -INFINITY && (!p.clip || !p.clip->empty())) {
    const Vec3& one = p.clip ? p.clip->points.front() : p.corner[0];
    if (point_floor(s, m, one) * (1 + 1e-9) - grow <= needed) return 0.0;
  }
  double low = INFINITY;
  if (p.clip) {
    p.clip->each_triangle([&](const Vec3* t) { low = std::min(low, triangle_floor(s, m, t)); });
  } else {
    const Vec3 t[2][3] = {{p.corner[0], p.corner[1], p.corner[3]}, {p.corner[0], p.corner[3], p.corner[2]}};
    for (const auto& x : t) low = std::min(low, triangle_floor(s, m, x));
  }
  if (!std::isfinite(low)) return 0.0;  // no piece: the pair's other bounds say so
  return std::max(0.0, low - grow);
}

int split_patch(const Body& body, const Patch& p, Patch out[4]) {
  const double sm = 0.5 * (p.s0 + p.s1), tm = 0.5 * (p.t0 + p.t1);
  const double ss[3] = {p.s0, sm, p.s1}, ts[3] = {p.t0, tm, p.t1};
  Vec3 g[3][3];
  g[0][0] = p.corner[0];
  g[2][0] = p.corner[1];
  g[0][2] = p.corner[2];
  g[2][2] = p.corner[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if ((i == 1 || j == 1)) g[i][j] = placed_point(body, p.face, ss[i], ts[j]);
  const compute::FaceTable& f = body.tables.faces[p.face];
  // A free edge does not change along t, a free vertex not at all (brep/free_elements.h):
  // halving those directions would only copy the patch. K still scales with the
  // square of the halved direction.
  const Face& face = body.model.faces[p.face];
  const int ns = face.free_vertex ? 1 : 2, nt = face.free_vertex || face.free_edge ? 1 : 2;
  const int step_s = 2 / ns, step_t = 2 / nt;
  int n = 0;
  for (int a = 0; a < 2; a += step_s)
    for (int b = 0; b < 2; b += step_t) {
      Patch q;
      q.face = p.face;
      q.s0 = ss[a]; q.s1 = ss[a + step_s]; q.t0 = ts[b]; q.t1 = ts[b + step_t];
      q.corner = {g[a][b], g[a + step_s][b], g[a][b + step_t], g[a + step_s][b + step_t]};
      // K / 4 from the parent, or the quarter's own bound from the span pieces it meets
      // (second_derivative_bounds cuts knot spans: a leaf over several pieces takes the
      // worst of them, its quarters only their own), whichever is smaller: both hold.
      const double shrink = ns * nt > 1 ? 0.25 : 1.0;
      float own[4];
      compute::cell_deviation(f, body.tables.lines.data(), body.tables.span_bounds.data(), q.s0, q.s1, q.t0, q.t1, own);
      constexpr double kRounding = 1 + 1e-7;  // as the leaves': float K, and the motion's rounding
      q.k = std::min(p.k * shrink, own[3] * kRounding);
      q.k_axis = {std::min(shrink * p.k_axis.x, own[0] * kRounding), std::min(shrink * p.k_axis.y, own[1] * kRounding),
                  std::min(shrink * p.k_axis.z, own[2] * kRounding)};
      q.frame = p.frame;
      q.inside = p.inside;
      set_box(q);
      if (!q.inside) {
        const int cls = compute::classify_cell(f, body.tables.segs.data(), q.s0, q.s1, q.t0, q.t1);
        if (cls == CELL_OUTSIDE) continue;
        q.inside = cls == CELL_INSIDE;
        if (!clip_patch(body, q)) continue;  // in the trims' band, yet no point of the face
      }
      out[n++] = q;
    }
  return n;
}

}  // namespace clearance
