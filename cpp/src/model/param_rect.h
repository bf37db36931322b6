// A rectangle of a face's (s, t): a cell's or a patch's, or where Newton may take a
// point. Its corners are numbered as the patches' are: (s0,t0), (s1,t0), (s0,t1), (s1,t1).
#pragma once

#include "clearance/vec.h"

namespace clearance {

struct ParamRect {
  double s0 = 0, s1 = 0, t0 = 0, t1 = 0;

  Vec2 corner(int k) const { return {k % 2 ? s1 : s0, k / 2 ? t1 : t0}; }
  // Its bounds along s (d = 0) or t (d = 1).
  double lo(int d) const { return d ? t0 : s0; }
  double hi(int d) const { return d ? t1 : s1; }
  // p in the closed rectangle.
  bool contains(Vec2 p) const { return p.x >= s0 && p.x <= s1 && p.y >= t0 && p.y <= t1; }
};

}  // namespace clearance
