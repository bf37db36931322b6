/* NURBS point and first derivatives at one (u, v): basis functions by the
 * triangular scheme (Piegl & Tiller A2.2) and their derivatives from degree p-1. */
#ifndef CLEARANCE_NURBS_EVAL_H
#define CLEARANCE_NURBS_EVAL_H
#include "prelude.h"

FN int find_span_g(GLOBAL const double* U, int p, int n, double x) {
  if (x >= U[n]) { int k = n - 1; while (k > p && U[k] == U[k + 1]) --k; return k; }
  if (x <= U[p]) { int k = p; while (k < n - 1 && U[k] == U[k + 1]) ++k; return k; }
  int lo = p, hi = n - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (U[mid] <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/* N[r] = N_{span-p+r,p}(x), D[r] its derivative. */
FN void basis_with_derivative(GLOBAL const double* U, int p, int span, double x, double* N, double* D) {
  double left[MAX_DEGREE + 1], right[MAX_DEGREE + 1], prev[MAX_DEGREE + 1];
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = x - U[span + 1 - j];
    right[j] = U[span + j] - x;
    if (j == p) for (int r = 0; r < p; ++r) prev[r] = N[r];  /* degree p-1 values */
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  if (p == 0) { D[0] = 0.0; return; }
  /* N'_{i,p} = p (N_{i,p-1} / (U_{i+p} - U_i) - N_{i+1,p-1} / (U_{i+p+1} - U_{i+1})) */
  for (int r = 0; r <= p; ++r) {
    int i = span - p + r;
    double da = U[i + p] - U[i], db = U[i + p + 1] - U[i + 1];  /* zero where the basis vanishes */
    double a = (r >= 1 && da > 0.0) ? prev[r - 1] / da : 0.0;
    double b = (r <= p - 1 && db > 0.0) ? prev[r] / db : 0.0;
    D[r] = p * (a - b);
  }
}

/* Point and first partials of face f at (u, v), into p[3], du[3], dv[3]. */
FN void surface_point(FaceTable f, GLOBAL const double* knots, GLOBAL const double* poles, double u, double v,
                      double* p, double* du, double* dv) {
  GLOBAL const double* U = knots + f.knots_u;
  GLOBAL const double* V = knots + f.knots_v;
  int su = find_span_g(U, f.degree_u, f.count_u, u);
  int sv = find_span_g(V, f.degree_v, f.count_v, v);
  double Nu[MAX_DEGREE + 1], Du[MAX_DEGREE + 1], Nv[MAX_DEGREE + 1], Dv[MAX_DEGREE + 1];
  basis_with_derivative(U, f.degree_u, su, u, Nu, Du);
  basis_with_derivative(V, f.degree_v, sv, v, Nv, Dv);
  double A[4] = {0, 0, 0, 0}, Au[4] = {0, 0, 0, 0}, Av[4] = {0, 0, 0, 0};
  for (int i = 0; i <= f.degree_u; ++i) {
    double row[4] = {0, 0, 0, 0}, rowv[4] = {0, 0, 0, 0};
    for (int j = 0; j <= f.degree_v; ++j) {
      GLOBAL const double* P = poles + 4 * (f.poles + (su - f.degree_u + i) * f.count_v + (sv - f.degree_v + j));
      for (int k = 0; k < 4; ++k) { row[k] += Nv[j] * P[k]; rowv[k] += Dv[j] * P[k]; }
    }
    for (int k = 0; k < 4; ++k) { A[k] += Nu[i] * row[k]; Au[k] += Du[i] * row[k]; Av[k] += Nu[i] * rowv[k]; }
  }
  double w = A[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = A[k] / w;
    du[k] = (Au[k] - Au[3] * p[k]) / w;
    dv[k] = (Av[k] - Av[3] * p[k]) / w;
  }
}

#endif

#ifndef CLEARANCE_GRID_POINT_AT
#define CLEARANCE_GRID_POINT_AT
/* Element g of the grid_points primitive. */
FN void grid_point_at(GLOBAL const FaceTable* faces, int nfaces, GLOBAL const int* grid_first,
                      GLOBAL const double* knots, GLOBAL const double* poles, GLOBAL const double* lines,
                      GLOBAL double* points, GLOBAL float* normals, int g) {
  FaceTable f = faces[face_of(grid_first, nfaces, g)];
  int li = g - f.grid, i = li / (f.nv + 1), j = li % (f.nv + 1);
  double p[3], du[3], dv[3];
  surface_point(f, knots, poles, lines[f.lines_u + i], lines[f.lines_v + j], p, du, dv);
  double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int k = 0; k < 3; ++k) {
    points[3 * g + k] = p[k];
    normals[3 * g + k] = len > 0.0 ? (float)(n[k] / len) : 0.0f;  /* degenerate point (pole, apex) */
  }
}
#endif
