/* Trim classification of one cell (docs/ARCHITECTURE.md, "Leaf boxes and trims"): boundary when a trim
 * segment meets the cell rectangle grown by the polyline's deviation band (the
 * paper's corner test misses loops that cross between corners); otherwise the
 * whole cell is on one side, and the even-odd test of its centre decides. */
#ifndef CLEARANCE_TRIM_CLASSIFY_H
#define CLEARANCE_TRIM_CLASSIFY_H
#include "prelude.h"
#include "even_odd.h"

/* Does segment (x0,y0)-(x1,y1) meet the rectangle [a0,a1] x [b0,b1]? (Liang-Barsky clipping) */
FN int segment_meets_rect(double x0, double y0, double x1, double y1, double a0, double a1, double b0, double b1) {
  double t0 = 0.0, t1 = 1.0, dx = x1 - x0, dy = y1 - y0;
  double p[4] = {-dx, dx, -dy, dy};
  double q[4] = {x0 - a0, a1 - x0, y0 - b0, b1 - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return 0;          /* parallel and outside */
    } else {
      double r = q[k] / p[k];
      if (p[k] < 0.0) { if (r > t1) return 0; if (r > t0) t0 = r; }
      else            { if (r < t0) return 0; if (r < t1) t1 = r; }
    }
  }
  return 1;
}

FN int classify_cell(FaceTable f, GLOBAL const double* segs, double u0, double u1, double v0, double v1) {
  if (!f.has_trims) return CELL_INSIDE;
  double band = (double)f.trim_band;
  int crossings = 0;
  double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
  for (int s = 0; s < f.nsegs; ++s) {
    GLOBAL const double* g = segs + 4 * (f.segs + s);
    if (segment_meets_rect(g[0], g[1], g[2], g[3], u0 - band, u1 + band, v0 - band, v1 + band)) return CELL_BOUNDARY;
    /* ray from the centre towards +u; half-open in v so a shared vertex counts once */
    if (ray_crosses(g[0], g[1], g[2], g[3], cu, cv)) crossings ^= 1;
  }
  return crossings ? CELL_INSIDE : CELL_OUTSIDE;
}

#endif

#ifndef CLEARANCE_CLASSIFY_AT
#define CLEARANCE_CLASSIFY_AT
FN int classify_cell_at(GLOBAL const FaceTable* faces, int nfaces, GLOBAL const int* cell_first,
                        GLOBAL const double* lines, GLOBAL const double* segs, int c) {
  FaceTable f = faces[face_of(cell_first, nfaces, c)];
  int li = c - f.cell, i = li / f.nv, j = li % f.nv;
  return classify_cell(f, segs, lines[f.lines_u + i], lines[f.lines_u + i + 1], lines[f.lines_v + j],
                       lines[f.lines_v + j + 1]);
}
#endif
