/* Per-cell surface deviation K (paper eq. 1-4, Filip et al.) from the per-span
 * second-derivative bounds, and the leaf box of a cell (corner box expanded by
 * K, rounded outward). docs/ARCHITECTURE.md, "Deviation bound K", "Leaf boxes and trims". */
#ifndef CLEARANCE_CELL_BOUNDS_H
#define CLEARANCE_CELL_BOUNDS_H
#include "prelude.h"

/* span_bounds layout, 12 floats per span (u-major): M_uu, M_uv, M_vv per axis (x, y, z)
 * then the three Euclidean norms, all rounded up. */
#define SPAN_STRIDE 12

/* Index of the last breakpoint <= x among n + 1 increasing breakpoints. */
FN int span_below(GLOBAL const double* b, int n, double x) {
  int lo = 0, hi = n - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (b[mid] <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/* The second-derivative bounds M of cell [u0,u1] x [v0,v1] of face f (span_bounds'
 * layout): the maxima over every span the open cell overlaps. */
FN void cell_span_bounds(FaceTable f, GLOBAL const double* lines, GLOBAL const float* span_bounds, double u0,
                         double u1, double v0, double v1, float* M) {
  GLOBAL const double* bu = lines + f.span_lines_u;
  GLOBAL const double* bv = lines + f.span_lines_v;
  int a0 = span_below(bu, f.span_nu, u0), b0 = span_below(bv, f.span_nv, v0);
  int a1 = a0, b1 = b0;
  while (a1 + 1 < f.span_nu && bu[a1 + 1] < u1) ++a1;
  while (b1 + 1 < f.span_nv && bv[b1 + 1] < v1) ++b1;
  for (int k = 0; k < SPAN_STRIDE; ++k) M[k] = 0.0f;
  for (int a = a0; a <= a1; ++a)
    for (int b = b0; b <= b1; ++b) {
      GLOBAL const float* s = span_bounds + SPAN_STRIDE * (f.spans + a * f.span_nv + b);
      for (int k = 0; k < SPAN_STRIDE; ++k) M[k] = fmax(M[k], s[k]);
    }
}

/* K of cell [u0,u1] x [v0,v1] of face f: out[0..2] K_axis, out[3] K_dist. */
FN void cell_deviation(FaceTable f, GLOBAL const double* lines, GLOBAL const float* span_bounds,
                       double u0, double u1, double v0, double v1, float* out) {
  float M[SPAN_STRIDE];
  cell_span_bounds(f, lines, span_bounds, u0, u1, v0, v1, M);
  double du = u1 - u0, dv = v1 - v0;
  /* eq. 4 with the cell's own sizes: K = (du^2 M1 + 2 du dv M2 + dv^2 M3) / 8 */
  for (int k = 0; k < 3; ++k)
    out[k] = round_up((du * du * M[k] + 2.0 * du * dv * M[3 + k] + dv * dv * M[6 + k]) * 0.125 * (1.0 + 1e-12));
  out[3] = round_up((du * du * M[9] + 2.0 * du * dv * M[10] + dv * dv * M[11]) * 0.125 * (1.0 + 1e-12));
}

/* Relative rounding of the grid points and of a motion applied to them. */
#define POINT_ROUNDING 1.0e-13

/* The box [lo, hi] expanded by e[0..2] plus `margin` (the evaluation's rounding) and
 * POINT_ROUNDING of the coordinates, rounded outward: the surface between the points it
 * was made of, evaluated in double, stays inside even where the box is flat (a plane).
 * An axis whose points were not all finite (finite[k] == 0) spans everything: never a
 * box that misses the surface. */
FN Box grown_box(const double* lo, const double* hi, const int* finite, const double* e, float margin) {
  Box b;
  for (int k = 0; k < 3; ++k) {
    double grow = e[k] + (double)margin + POINT_ROUNDING * fmax(fabs(lo[k]), fabs(hi[k]));
    double l = lo[k] - grow, h = hi[k] + grow;
    if (!(finite[k] && isfinite(l) && isfinite(h))) {
      l = -INFINITY;
      h = INFINITY;
    }
    b.lo[k] = round_down(l);
    b.hi[k] = round_up(h);
  }
  return b;
}

/* Box of the cell's four grid points, grown_box'ed by e. */
FN Box corner_box(const double* p00, const double* p10, const double* p01, const double* p11, const float* e,
                  float margin) {
  double lo[3], hi[3], grow[3];
  int finite[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = fmin(fmin(p00[k], p10[k]), fmin(p01[k], p11[k]));
    hi[k] = fmax(fmax(p00[k], p10[k]), fmax(p01[k], p11[k]));
    /* fmin and fmax drop a NaN operand, so test every input */
    finite[k] = isfinite(p00[k]) && isfinite(p10[k]) && isfinite(p01[k]) && isfinite(p11[k]);
    grow[k] = (double)e[k];
  }
  return grown_box(lo, hi, finite, grow, margin);
}

FN Box box_union(Box a, Box b) {
  Box r;
  for (int k = 0; k < 3; ++k) { r.lo[k] = fmin(a.lo[k], b.lo[k]); r.hi[k] = fmax(a.hi[k], b.hi[k]); }
  return r;
}

/* A rigid motion x' = R x + t, R row-major in m[0..8], t in m[9..11]. */
FN void apply_motion(GLOBAL const double* m, const double* x, double* y) {
  for (int k = 0; k < 3; ++k) y[k] = m[3 * k] * x[0] + m[3 * k + 1] * x[1] + m[3 * k + 2] * x[2] + m[9 + k];
}

#endif

#ifndef CLEARANCE_CELL_ELEMENTS
#define CLEARANCE_CELL_ELEMENTS
FN void cell_corners(FaceTable f, GLOBAL const double* points, int li, double* p00, double* p10, double* p01,
                     double* p11) {
  int i = li / f.nv, j = li % f.nv, row = f.nv + 1;
  GLOBAL const double* g = points + 3 * (f.grid + i * row + j);
  for (int k = 0; k < 3; ++k) {
    p00[k] = g[k];
    p01[k] = g[3 + k];
    p10[k] = g[3 * row + k];
    p11[k] = g[3 * row + 3 + k];
  }
}

/* Element c of leaf_cells: K of the cell (4 floats at k + 4c) and its leaf box. */
FN void leaf_cell_at(GLOBAL const FaceTable* faces, int nfaces, GLOBAL const int* cell_first,
                     GLOBAL const double* lines, GLOBAL const float* span_bounds, GLOBAL const double* points,
                     GLOBAL const uchar* classes, GLOBAL float* k, GLOBAL Box* nodes, int c) {
  FaceTable f = faces[face_of(cell_first, nfaces, c)];
  int li = c - f.cell, i = li / f.nv, j = li % f.nv;
  float K[4];
  cell_deviation(f, lines, span_bounds, lines[f.lines_u + i], lines[f.lines_u + i + 1], lines[f.lines_v + j],
                 lines[f.lines_v + j + 1], K);
  for (int q = 0; q < 4; ++q) k[4 * c + q] = K[q];
  double p00[3], p10[3], p01[3], p11[3];
  cell_corners(f, points, li, p00, p10, p01, p11);
  nodes[f.node + li] = classes[c] == CELL_OUTSIDE ? empty_box() : corner_box(p00, p10, p01, p11, K, f.eval_margin);
}

/* Element c of refit_cells: moved corners, expanded by K_dist (rotation invariant); a
 * boundary cell with pieces inside the trims (CellPieces: piece_first[c] < piece_first[c + 1]),
 * the moved points of those pieces, expanded by K_dist and their radius piece_grow[c]: the
 * surface inside the trims lies that near them. */
FN void refit_cell_at(GLOBAL const FaceTable* faces, int nfaces, GLOBAL const int* cell_first,
                      GLOBAL const double* points, GLOBAL const uchar* classes, GLOBAL const float* k,
                      GLOBAL const int* piece_first, GLOBAL const double* piece_points,
                      GLOBAL const float* piece_grow, int has_pieces, GLOBAL const double* motion, GLOBAL Box* nodes,
                      int c) {
  FaceTable f = faces[face_of(cell_first, nfaces, c)];
  int li = c - f.cell;
  if (classes[c] == CELL_OUTSIDE) { nodes[f.node + li] = empty_box(); return; }
  float kd = k[4 * c + 3];
  if (has_pieces && piece_first[c + 1] > piece_first[c]) {
    double q[3], lo[3], hi[3], grow[3];
    int finite[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = INFINITY;
      hi[a] = -INFINITY;
      finite[a] = 1;
      grow[a] = (double)kd + (double)piece_grow[c];
    }
    /* Branch-free, so that it vectorizes: a NaN or infinity anywhere makes `bad` NaN
     * (x - x is 0 only for finite x), and the comparisons keep lo and hi finite. */
    double bad[3] = {0, 0, 0};
    for (int p = piece_first[c]; p < piece_first[c + 1]; ++p) {
      double x[3] = {piece_points[3 * p], piece_points[3 * p + 1], piece_points[3 * p + 2]};
      apply_motion(motion, x, q);
      for (int a = 0; a < 3; ++a) {
        bad[a] += q[a] - q[a];
        lo[a] = q[a] < lo[a] ? q[a] : lo[a];
        hi[a] = q[a] > hi[a] ? q[a] : hi[a];
      }
    }
    for (int a = 0; a < 3; ++a) finite[a] = bad[a] == 0;
    nodes[f.node + li] = grown_box(lo, hi, finite, grow, f.eval_margin);
    return;
  }
  double p00[3], p10[3], p01[3], p11[3], q00[3], q10[3], q01[3], q11[3];
  cell_corners(f, points, li, p00, p10, p01, p11);
  apply_motion(motion, p00, q00);
  apply_motion(motion, p10, q10);
  apply_motion(motion, p01, q01);
  apply_motion(motion, p11, q11);
  float e[3] = {kd, kd, kd};
  nodes[f.node + li] = corner_box(q00, q10, q01, q11, e, f.eval_margin);
}
#endif
