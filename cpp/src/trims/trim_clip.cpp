#include "trims/trim_clip.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "compute/kernel_types.h"
#include "model/plane_geometry.h"

namespace clearance {

namespace {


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

void add_piece(TrimClip& out, std::initializer_list<Vec3> vertices) {
  out.points.insert(out.points.end(), vertices);
  out.ends.push_back(int(out.points.size()));
}

// The clip of one of the patch's two triangles: q in (s, t), X placed. The trim curve
// lies within its polyline's deviation delta: the region's points in the triangle are
// within delta of the polygonal region inside the triangle grown by delta (about its
// incentre: each side moves out by delta). Only segments near the grown triangle
// count, and only curved (non-exact) ones need the allowance.
class TriangleClip {
 public:
  TriangleClip(const TrimIndex& trims, const Vec2 (&q)[3], const Vec3 (&X)[3])
      : trims_(trims), q_{q[0], q[1], q[2]}, X_{X[0], X[1], X[2]}, T_{q[0], q[1], q[2]} {}

  // Side lengths opposite each corner, the inradius and the incentre; false for a
  // degenerate cell (no inradius).
  bool incircle() {
    const Vec2* q = q_;
    side_[0] = std::hypot(q[1].x - q[2].x, q[1].y - q[2].y);
    side_[1] = std::hypot(q[2].x - q[0].x, q[2].y - q[0].y);
    side_[2] = std::hypot(q[0].x - q[1].x, q[0].y - q[1].y);
    per_ = side_[0] + side_[1] + side_[2];
    r_ = std::fabs(cross(q[0], q[1], q[2])) / per_;
    I_ = {(side_[0] * q[0].x + side_[1] * q[1].x + side_[2] * q[2].x) / per_,
          (side_[0] * q[0].y + side_[1] * q[1].y + side_[2] * q[2].y) / per_};
    return r_ > 0;
  }

  // The segments near T, the triangle grown by the largest deviation among them: a
  // curved segment near grows it, and the look is repeated, a few times at most. False
  // where that does not settle.
  bool gather_near(std::vector<const Seg*>& near) {
    bool settled = false;
    for (int pass = 0; pass < 4 && !settled; ++pass) {
      const double f = (r_ + delta_) / r_ * (1 + 1e-12);
      for (int k = 0; k < 3; ++k)
        T_[k] = delta_ > 0 ? Vec2{I_.x + f * (q_[k].x - I_.x), I_.y + f * (q_[k].y - I_.y)} : q_[k];
      // Near: meeting the grown triangle's box, with a hair for the rounding of the lines.
      const Vec2* T = T_;
      const double hair = 1e-12 * (std::fabs(T[0].x) + std::fabs(T[0].y) + per_);
      const double lo_s = std::min({T[0].x, T[1].x, T[2].x}) - hair, hi_s = std::max({T[0].x, T[1].x, T[2].x}) + hair;
      const double lo_t = std::min({T[0].y, T[1].y, T[2].y}) - hair, hi_t = std::max({T[0].y, T[1].y, T[2].y}) + hair;
      near.clear();
      double grown = 0;
      trims_.each_near(lo_s, hi_s, lo_t, hi_t, [&](const Seg& g) {
        near.push_back(&g);
        grown = std::max(grown, g.deviation);
      });
      settled = grown <= delta_;
      delta_ = std::max(delta_, grown);
    }
    return settled;
  }

  // The polygonal region inside T is bounded by pieces of T's edges and of trim
  // segments: the hull of their end points holds it. A segment along an edge of T
  // adds no crossing; its end points (in T) and T's corners on it stand in.
  void region_points(const std::vector<const Seg*>& near, std::vector<Vec2>& v) const {
    v.clear();
    for (const Vec2& p : T_)
      if (trims_.inside(p) || std::any_of(near.begin(), near.end(), [&](const Seg* g) { return on_segment(*g, p); }))
        v.push_back(p);  // a corner on a trim segment: the region's closure reaches it
    for (const Seg* g : near) {
      if (in_triangle(T_, g->a)) v.push_back(g->a);
      if (in_triangle(T_, g->b)) v.push_back(g->b);
      Vec2 m;
      for (int k = 0; k < 3; ++k)
        if (meet(T_[k], T_[(k + 1) % 3], g->a, g->b, m)) v.push_back(m);
    }
  }

  // The hull of v (in (s, t)) mapped to the world by the triangle's affine interpolant
  // L, a piece of out; L's largest stretch carries delta into out's radius.
  void add_hull_piece(std::vector<Vec2>& v, std::vector<Vec2>& h, TrimClip& out) const {
    const Vec2* q = q_;
    const Vec3* X = X_;
    const double m00 = q[1].x - q[0].x, m01 = q[2].x - q[0].x, m10 = q[1].y - q[0].y, m11 = q[2].y - q[0].y;
    const double det = m00 * m11 - m01 * m10;
    const Vec3 e1 = X[1] - X[0], e2 = X[2] - X[0];
    auto L = [&](Vec2 p) {
      const double dx = p.x - q[0].x, dy = p.y - q[0].y;
      const double alpha = (m11 * dx - m01 * dy) / det, beta = (-m10 * dx + m00 * dy) / det;
      return X[0] + alpha * e1 + beta * e2;
    };
    if (delta_ > 0) {
      const Vec3 js = (m11 / det) * e1 - (m10 / det) * e2, jt = (-m01 / det) * e1 + (m00 / det) * e2;
      out.radius = std::max(out.radius, delta_ * std::sqrt(dot(js, js) + dot(jt, jt)) * (1 + 1e-9));
    }
    convex_hull(v, h);
    for (const Vec2& c : h) out.points.push_back(L(c));  // an affine image of a convex polygon is one
    out.ends.push_back(int(out.points.size()));
  }

  // The whole triangle standing for its part inside the trims.
  void add_whole(TrimClip& out) const { add_piece(out, {X_[0], X_[1], X_[2]}); }

 private:
  const TrimIndex& trims_;
  const Vec2 q_[3];
  const Vec3 X_[3];
  Vec2 T_[3];  // the triangle grown by delta_
  double side_[3] = {0, 0, 0}, per_ = 0, r_ = 0;
  Vec2 I_;
  double delta_ = 0;
};

}  // namespace

TrimClip clip_to_trims(const TrimIndex& trims, const ParamRect& rect, const std::array<Vec3, 4>& corner) {
  TrimClip out;
  out.points.reserve(12);  // two pieces of a few vertices each
  out.ends.reserve(2);
  const Vec2 uv[4] = {rect.corner(0), rect.corner(1), rect.corner(2), rect.corner(3)};
  for (int t = 0; t < 2; ++t) {  // the leaf kernels' diagonal
    const int ix[3] = {compute::patch_triangle_corner(t, 0), compute::patch_triangle_corner(t, 1),
                       compute::patch_triangle_corner(t, 2)};
    const Vec2 q[3] = {uv[ix[0]], uv[ix[1]], uv[ix[2]]};
    const Vec3 X[3] = {corner[ix[0]], corner[ix[1]], corner[ix[2]]};
    TriangleClip clip(trims, q, X);
    // Scratch kept per thread: a refinement round clips thousands of patches.
    thread_local std::vector<const Seg*> near;
    thread_local std::vector<Vec2> v, h;
    if (!clip.incircle() || !clip.gather_near(near)) {  // a degenerate cell, or unsettled: the whole triangle
      clip.add_whole(out);
      continue;
    }
    clip.region_points(near, v);
    if (v.empty()) continue;
    clip.add_hull_piece(v, h, out);
  }
  return out;
}

}  // namespace clearance
