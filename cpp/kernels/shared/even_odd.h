/* The even-odd rule's one step, for every inside test of the trims (the kernels' cell
 * classification, the C++ point tests): does the ray from p towards +s cross segment
 * a-b? Half-open in t, so a vertex shared by two segments counts once. The crossing's
 * s is taken from a, the segment's first point: callers keep their segments' order,
 * the rounding depends on it. */
#ifndef CLEARANCE_EVEN_ODD_H
#define CLEARANCE_EVEN_ODD_H
#include "prelude.h"

FN int ray_crosses(double ax, double ay, double bx, double by, double px, double py) {
  if ((ay > py) != (by > py)) {
    const double x = ax + (py - ay) * (bx - ax) / (by - ay);
    return px < x;
  }
  return 0;
}

#endif
