// Small geometry in a plane (a face's (s, t), a section across an axis), written once
// for the trims, the chord bounds and the contact proofs.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "clearance/vec.h"

namespace clearance {

// (a - o) x (b - o): positive where o, a, b turn counter-clockwise.
inline double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// The distance from p to the segment ab (the foot clamped to it).
inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double f = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - f * dx, p.y - a.y - f * dy);
}

// The convex hull of the points p (sorted and deduplicated in place), counter-clockwise,
// into h (Andrew's monotone chain); fewer than three distinct points are their own hull.
inline void convex_hull(std::vector<Vec2>& p, std::vector<Vec2>& h) {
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

}  // namespace clearance
