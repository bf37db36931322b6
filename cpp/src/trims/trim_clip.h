// The part of a boundary patch that lies inside its face's trims, as convex
// planar pieces of the patch's two triangles. A boundary patch's triangle bound
// covers the whole cell, also the surface beyond the trim, so it converges only
// linearly in the cell size where a minimum lies on a curved trim edge; the
// clipped pieces converge quadratically (the trim curve's sagitta in the cell),
// down to the trim polylines' own deviation.
#pragma once

#include <array>
#include <vector>

#include "clearance/model.h"
#include "clearance/vec.h"
#include "model/param_rect.h"
#include "trims/trim_index.h"

namespace clearance {

// f(const Vec3 triangle[3]) for the fan of triangles of the convex polygon p[0..n)
// (a point or a segment as one degenerate triangle).
template <class F> void each_fan_triangle(const Vec3* p, int n, F&& f) {
  if (n < 3) {
    const Vec3 t[3] = {p[0], p[n - 1], p[n - 1]};
    f(t);
  }
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3 t[3] = {p[0], p[k], p[k + 1]};
    f(t);
  }
}

// The pieces: at most one per triangle of the patch, each a convex planar polygon
// (its vertices in order; a point or a segment where the region is that thin), in
// world coordinates.
struct TrimClip {
  std::vector<Vec3> points;  // the pieces' vertices, piece after piece
  std::vector<int> ends;     // piece k is points[ends[k - 1] .. ends[k]); empty: no point of the face in the patch
  double radius = 0;         // extra allowance for the trim polylines' deviation, mapped to 3D

  bool empty() const { return ends.empty(); }
  // f(const Vec3* vertices, int count) for each piece.
  template <class F> void each_piece(F&& f) const {
    for (size_t k = 0, at = 0; k < ends.size(); at = size_t(ends[k++])) f(points.data() + at, int(ends[k] - at));
  }
  // f(const Vec3 triangle[3]) for the triangles of each piece's fan.
  template <class F> void each_triangle(F&& f) const {
    each_piece([&](const Vec3* p, int n) { each_fan_triangle(p, n, f); });
  }
};

// trims: the patch's face's trim index (Body::trims); rect its rectangle; corner: its four
// placed corner points (s0,t0), (s1,t0), (s0,t1), (s1,t1), whose triangles
// (c0, c1, c3) and (c0, c3, c2) the surface deviation bound K refers to.
// The surface over the patch, inside the trims, lies within K + radius of
// the union of the pieces.
TrimClip clip_to_trims(const TrimIndex& trims, const ParamRect& rect, const std::array<Vec3, 4>& corner);

}  // namespace clearance
