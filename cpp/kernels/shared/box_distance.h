/* Minimum and maximum distance between two boxes (paper eq. 13-20) and from a
 * point to a box (eq. 5-12, the point given as the degenerate box of its
 * outward-rounded coordinates). Per axis the paper's centre form
 *   dmax = |c_a - c_b| + h_a + h_b,   dmin = max(|c_a - c_b| - h_a - h_b, 0)
 * is evaluated as the equal bound differences max(a.hi - b.lo, b.hi - a.lo)
 * and max(a.lo - b.hi, b.lo - a.hi, 0): one rounding each, relative to the
 * result rather than to the coordinates. A relative margin above the
 * accumulated rounding (3.5 ulp) keeps min below and max above the exact values. */
#ifndef CLEARANCE_BOX_DISTANCE_H
#define CLEARANCE_BOX_DISTANCE_H
#include "prelude.h"

#define DIST_MARGIN 4.0e-7f

FN MinMax box_box_minmax(Box a, Box b) {
  float mn = 0.0f, mx = 0.0f;
  for (int k = 0; k < 3; ++k) {
    float dmin = fmax(fmax(a.lo[k] - b.hi[k], b.lo[k] - a.hi[k]), 0.0f);  /* eq. 17-19 */
    float dmax = fmax(a.hi[k] - b.lo[k], b.hi[k] - a.lo[k]);               /* eq. 13-15 */
    mn += dmin * dmin;
    mx += dmax * dmax;
  }
  MinMax r;
  r.min = sqrt(mn) * (1.0f - DIST_MARGIN);  /* eq. 20 */
  r.max = sqrt(mx) * (1.0f + DIST_MARGIN);  /* eq. 16 */
  return r;
}

/* eq. 5-12: the point box has lo == hi up to rounding, so this is the same formula. */
FN MinMax point_box_minmax(Box point, Box b) { return box_box_minmax(point, b); }

#endif
