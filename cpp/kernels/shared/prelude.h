/* Compiles as OpenCL C 1.2 (kernels) and as C++ (the CPU backend): the element
 * functions of every primitive are written once, here and beside it.
 * GLOBAL marks pointers into device memory; FN marks helper functions. */
#ifndef CLEARANCE_PRELUDE_H
#define CLEARANCE_PRELUDE_H

#ifdef __OPENCL_VERSION__
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#define GLOBAL __global
#define FN inline
#else
#include <math.h>
#include <cmath>
#define GLOBAL
#define FN static inline
using std::nextafter;
using std::isfinite;
typedef unsigned char uchar;
/* fmax and fmin as OpenCL C defines them (a NaN operand loses to a number), inline:
 * the C library's are calls (fmaxf@plt), which made most of a box pair's time. */
FN float fmax(float a, float b) { return a > b ? a : (b == b ? b : a); }
FN float fmin(float a, float b) { return a < b ? a : (b == b ? b : a); }
FN double fmax(double a, double b) { return a > b ? a : (b == b ? b : a); }
FN double fmin(double a, double b) { return a < b ? a : (b == b ? b : a); }
#endif

#define MAX_DEGREE 15

/* Trim classification of a cell (docs/ARCHITECTURE.md, "Leaf boxes and trims"). */
#define CELL_INSIDE 0
#define CELL_OUTSIDE 1
#define CELL_BOUNDARY 2

/* An axis-aligned box in float, rounded outward; empty when lo > hi. */
typedef struct {
  float lo[3];
  float hi[3];
} Box;

typedef struct {
  float min;
  float max;
} MinMax;

/* Everything a kernel needs about one face of a body; ints only, so that the
 * layout is the same in C++ and OpenCL C. Offsets index the body's arrays. */
typedef struct {
  int degree_u, degree_v, count_u, count_v;
  int knots_u, knots_v;       /* offsets into knots[] */
  int poles;                  /* offset into poles[] (4 doubles each, homogeneous) */
  int nu, nv;                 /* cells per direction */
  int lines_u, lines_v;       /* offsets into lines[]: nu + 1 and nv + 1 grid parameters */
  int grid;                   /* first grid point, (nu + 1) * (nv + 1) of them, u-major */
  int cell;                   /* first cell, nu * nv of them, u-major */
  int node;                   /* first hierarchy node: the face's leaves, one per cell, u-major */
  int spans, span_nu, span_nv;      /* offset into span_bounds[] (12 floats each), span counts */
  int span_lines_u, span_lines_v;   /* offsets into lines[]: span_nu + 1, span_nv + 1 breakpoints */
  int segs, nsegs;            /* offset into segs[] (4 doubles each: s0 t0 s1 t1), count */
  float trim_band;            /* max trim polyline deviation: the classification's safety band */
  float eval_margin;          /* rounding of a double evaluation, from the poles' magnitude */
  int has_trims;              /* 0: the whole rectangle is the face */
} FaceTable;

FN Box empty_box(void) {
  Box b;
  for (int k = 0; k < 3; ++k) { b.lo[k] = INFINITY; b.hi[k] = -INFINITY; }
  return b;
}

FN int box_is_empty(Box b) { return !(b.lo[0] <= b.hi[0]); }

/* The float just below / above a double: boxes rounded outward contain the double box. */
FN float round_down(double x) {
  float f = (float)x;
  if ((double)f > x) f = nextafter(f, -INFINITY);
  return f;
}
FN float round_up(double x) {
  float f = (float)x;
  if ((double)f < x) f = nextafter(f, INFINITY);
  return f;
}

/* Index of the face whose range [first[f], first[f+1]) holds `index`: binary search on a
 * prefix table of nfaces + 1 entries. */
FN int face_of(GLOBAL const int* first, int nfaces, int index) {
  int lo = 0, hi = nfaces - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (first[mid] <= index) lo = mid; else hi = mid - 1;
  }
  return lo;
}

#endif
