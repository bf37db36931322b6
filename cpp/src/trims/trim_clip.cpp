#include "trims/trim_clip.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace clearance {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

using Seg = TrimSegment;

// Where segments pq and ab meet, if they do.
bool meet(Vec2 p, Vec2 q, Vec2 a, Vec2 b, Vec2& out) {
  const double d = (q.x - p.x) * (b.y - a.y) - (q.y - p.y) * (b.x - a.x);
  if (d == 0) return false;
  const double u = ((a.x - p.x) * (b.y - a.y) - (a.y - p.y) * (b.x - a.x)) / d;
  const double v = ((a.x - p.x) * (q.y - p.y) - (a.y - p.y) * (q.x - p.x)) / d;
  if (u < 0 || u > 1 || v < 0 || v > 1) return false;
  out = {p.x + u * (q.x - p.x), p.y + u * (q.y - p.y)};
  return true;
}

// p on segment g, to rounding: the closure of the region holds it.
bool on_segment(const Seg& g, Vec2 p) {
  const double lx = g.b.x - g.a.x, ly = g.b.y - g.a.y, len2 = lx * lx + ly * ly;
  const double scale = std::fabs(g.a.x) + std::fabs(g.a.y) + std::fabs(g.b.x) + std::fabs(g.b.y);
  const double f = len2 > 0 ? ((p.x - g.a.x) * lx + (p.y - g.a.y) * ly) / len2 : 0.0;
  if (f < 0 || f > 1) return false;
  return std::hypot(p.x - g.a.x - f * lx, p.y - g.a.y - f * ly) <= 1e-12 * scale;
}

bool in_triangle(const Vec2 t[3], Vec2 p) {
  const double a = cross(t[0], t[1], p), b = cross(t[1], t[2], p), c = cross(t[2], t[0], p);
  return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

// Convex hull (counter-clockwise) of the points p, sorted in place, into h.
void hull(std::vector<Vec2>& p, std::vector<Vec2>& h) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }), p.end());
  if (p.size() < 3) {
    h = p;
    return;
  }
  h.resize(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lo = k + 1; i-- > 0;) {
    while (k >= lo && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
}

}  // namespace

TrimClip clip_to_trims(const TrimIndex& trims, double s0, double s1, double t0, double t1,
                       const std::array<Vec3, 4>& corner) {
  TrimClip out;
  out.points.reserve(12);  // two pieces of a few vertices each
  out.ends.reserve(2);
  const Vec2 uv[4] = {{s0, t0}, {s1, t0}, {s0, t1}, {s1, t1}};
  const int tri[2][3] = {{0, 1, 3}, {0, 3, 2}};  // the leaf kernels' diagonal
  for (const auto& ix : tri) {
    const Vec2 q[3] = {uv[ix[0]], uv[ix[1]], uv[ix[2]]};
    const Vec3 X[3] = {corner[ix[0]], corner[ix[1]], corner[ix[2]]};
    // The trim curve lies within its polyline's deviation delta: the region's points in
    // the triangle are within delta of the polygonal region inside the triangle grown
    // by delta (about its incentre: each side moves out by delta). Only segments near
    // the grown triangle count, and only curved (non-exact) ones need the allowance.
    Vec2 T[3] = {q[0], q[1], q[2]};
    // Side lengths opposite each corner, the inradius and the incentre.
    const double side[3] = {std::hypot(q[1].x - q[2].x, q[1].y - q[2].y), std::hypot(q[2].x - q[0].x, q[2].y - q[0].y),
                            std::hypot(q[0].x - q[1].x, q[0].y - q[1].y)};
    const double per = side[0] + side[1] + side[2];
    const double r = std::fabs(cross(q[0], q[1], q[2])) / per;
    const Vec2 I{(side[0] * q[0].x + side[1] * q[1].x + side[2] * q[2].x) / per,
                 (side[0] * q[0].y + side[1] * q[1].y + side[2] * q[2].y) / per};
    auto add_piece = [&](std::initializer_list<Vec3> vertices) {
      out.points.insert(out.points.end(), vertices);
      out.ends.push_back(int(out.points.size()));
    };
    if (!(r > 0)) {  // a degenerate cell: its whole triangle stands for it
      add_piece({X[0], X[1], X[2]});
      continue;
    }
    // Scratch kept per thread: a refinement round clips thousands of patches.
    thread_local std::vector<const Seg*> near;
    thread_local std::vector<Vec2> v, h;
    double delta = 0;
    bool settled = false;
    for (int pass = 0; pass < 4 && !settled; ++pass) {
      const double f = (r + delta) / r * (1 + 1e-12);
      for (int k = 0; k < 3; ++k) T[k] = delta > 0 ? Vec2{I.x + f * (q[k].x - I.x), I.y + f * (q[k].y - I.y)} : q[k];
      // Near: meeting the grown triangle's box, with a hair for the rounding of the lines.
      const double hair = 1e-12 * (std::fabs(T[0].x) + std::fabs(T[0].y) + per);
      const double lo_s = std::min({T[0].x, T[1].x, T[2].x}) - hair, hi_s = std::max({T[0].x, T[1].x, T[2].x}) + hair;
      const double lo_t = std::min({T[0].y, T[1].y, T[2].y}) - hair, hi_t = std::max({T[0].y, T[1].y, T[2].y}) + hair;
      near.clear();
      double grown = 0;
      trims.each_near(lo_s, hi_s, lo_t, hi_t, [&](const Seg& g) {
        near.push_back(&g);
        grown = std::max(grown, g.deviation);
      });
      settled = grown <= delta;
      delta = std::max(delta, grown);  // a curved segment near: grow by its deviation and look again
    }
    if (!settled) {
      add_piece({X[0], X[1], X[2]});
      continue;
    }
    // The polygonal region inside T is bounded by pieces of T's edges and of trim
    // segments: the hull of their end points holds it. A segment along an edge of T
    // adds no crossing; its end points (in T) and T's corners on it stand in.
    v.clear();
    for (const Vec2& p : T)
      if (trims.inside(p) || std::any_of(near.begin(), near.end(), [&](const Seg* g) { return on_segment(*g, p); }))
        v.push_back(p);  // a corner on a trim segment: the region's closure reaches it
    for (const Seg* g : near) {
      if (in_triangle(T, g->a)) v.push_back(g->a);
      if (in_triangle(T, g->b)) v.push_back(g->b);
      Vec2 m;
      for (int k = 0; k < 3; ++k)
        if (meet(T[k], T[(k + 1) % 3], g->a, g->b, m)) v.push_back(m);
    }
    if (v.empty()) continue;
    // The triangle's affine interpolant L: UV -> world, and its largest stretch.
    const double m00 = q[1].x - q[0].x, m01 = q[2].x - q[0].x, m10 = q[1].y - q[0].y, m11 = q[2].y - q[0].y;
    const double det = m00 * m11 - m01 * m10;
    const Vec3 e1 = X[1] - X[0], e2 = X[2] - X[0];
    auto L = [&](Vec2 p) {
      const double dx = p.x - q[0].x, dy = p.y - q[0].y;
      const double alpha = (m11 * dx - m01 * dy) / det, beta = (-m10 * dx + m00 * dy) / det;
      return X[0] + alpha * e1 + beta * e2;
    };
    if (delta > 0) {
      const Vec3 js = (m11 / det) * e1 - (m10 / det) * e2, jt = (-m01 / det) * e1 + (m00 / det) * e2;
      out.radius = std::max(out.radius, delta * std::sqrt(dot(js, js) + dot(jt, jt)) * (1 + 1e-9));
    }
    hull(v, h);
    for (const Vec2& c : h) out.points.push_back(L(c));  // an affine image of a convex polygon is one
    out.ends.push_back(int(out.points.size()));
  }
  return out;
}

}  // namespace clearance
