/* The refinement's per-pair work (paper sec. 5.1-5.3, docs/ARCHITECTURE.md, "Refinement"): a certified lower
 * bound of the distance between the surfaces of two patches, from their boxes,
 * separating axes, the hulls of their corners or of their pieces inside the trims
 * (GJK), and their triangles' exact distance, less both surface deviations K. The
 * same function bounds a round's pairs on the CPU backend's threads and in one
 * OpenCL launch; query/refinement/patch.h says what each step is for.
 *
 * Points are 3 doubles in a row. A patch's pieces are its trim clip's convex polygons
 * (trims/trim_clip.h), or, for a patch inside its trims, its two triangles
 * (c0, c1, c3) and (c0, c3, c2): the leaf kernels' diagonal. */
#ifndef CLEARANCE_PATCH_BOUND_H
#define CLEARANCE_PATCH_BOUND_H
#include "prelude.h"

typedef struct {
  double x, y, z;
} D3;

FN D3 d3(double x, double y, double z) {
  D3 r;
  r.x = x; r.y = y; r.z = z;
  return r;
}
FN D3 d3_at(GLOBAL const double* p) { return d3(p[0], p[1], p[2]); }
FN D3 d3_add(D3 a, D3 b) { return d3(a.x + b.x, a.y + b.y, a.z + b.z); }
FN D3 d3_sub(D3 a, D3 b) { return d3(a.x - b.x, a.y - b.y, a.z - b.z); }
FN D3 d3_scale(double s, D3 a) { return d3(s * a.x, s * a.y, s * a.z); }
FN double d3_dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
FN D3 d3_cross(D3 a, D3 b) { return d3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
FN double d3_norm(D3 a) { return sqrt(d3_dot(a, a)); }
/* The smaller and larger of two, the first on a tie: the order the bounds were proved in. */
FN double min2(double a, double b) { return b < a ? b : a; }
FN double max2(double a, double b) { return a < b ? b : a; }
FN double clamp01(double x) { return x < 0.0 ? 0.0 : (1.0 < x ? 1.0 : x); }

/* ---- Exact triangle distances in double (0 where the triangles meet) ---- */

/* Does segment p0-p1 cross triangle abc (closed)? Signed volumes, exact up to rounding;
 * near-misses are caught anyway by the segment and vertex distances, which are ~0 there. */
FN int segment_crosses_triangle(D3 p0, D3 p1, D3 a, D3 b, D3 c) {
  const D3 n = d3_cross(d3_sub(b, a), d3_sub(c, a));
  const double d0 = d3_dot(n, d3_sub(p0, a)), d1 = d3_dot(n, d3_sub(p1, a));
  if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0) || d0 == d1) return 0;
  const D3 x = d3_add(p0, d3_scale(d0 / (d0 - d1), d3_sub(p1, p0)));
  const double s1 = d3_dot(d3_cross(d3_sub(b, a), d3_sub(x, a)), n);
  const double s2 = d3_dot(d3_cross(d3_sub(c, b), d3_sub(x, b)), n);
  const double s3 = d3_dot(d3_cross(d3_sub(a, c), d3_sub(x, c)), n);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

/* Ericson, Real-Time Collision Detection 5.1.9, clamped to both segments; degenerate
 * segments handled. */
FN double segment_segment_distance(D3 p0, D3 p1, D3 q0, D3 q1) {
  const D3 d1 = d3_sub(p1, p0), d2 = d3_sub(q1, q0), r = d3_sub(p0, q0);
  const double a = d3_dot(d1, d1), e = d3_dot(d2, d2), f = d3_dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return d3_norm(r);
  if (a <= 0) {
    t = clamp01(f / e);
  } else {
    const double c = d3_dot(d1, r);
    if (e <= 0) {
      s = clamp01(-c / a);
    } else {
      const double b = d3_dot(d1, d2), den = a * e - b * b;
      s = den > 0 ? clamp01((b * f - c * e) / den) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  return d3_norm(d3_sub(d3_add(p0, d3_scale(s, d1)), d3_add(q0, d3_scale(t, d2))));
}

/* Ericson 5.1.5: the closest point by Voronoi regions. */
FN double point_triangle_distance(D3 p, D3 a, D3 b, D3 c) {
  const D3 ab = d3_sub(b, a), ac = d3_sub(c, a), ap = d3_sub(p, a);
  const double d1 = d3_dot(ab, ap), d2 = d3_dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return d3_norm(ap);
  const D3 bp = d3_sub(p, b);
  const double d3v = d3_dot(ab, bp), d4 = d3_dot(ac, bp);
  if (d3v >= 0 && d4 <= d3v) return d3_norm(bp);
  const double vc = d1 * d4 - d3v * d2;
  if (vc <= 0 && d1 >= 0 && d3v <= 0) return d3_norm(d3_sub(p, d3_add(a, d3_scale(d1 / (d1 - d3v), ab))));
  const D3 cp = d3_sub(p, c);
  const double d5 = d3_dot(ab, cp), d6 = d3_dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return d3_norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return d3_norm(d3_sub(p, d3_add(a, d3_scale(d2 / (d2 - d6), ac))));
  const double va = d3v * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3v) >= 0 && (d5 - d6) >= 0)
    return d3_norm(d3_sub(p, d3_add(b, d3_scale((d4 - d3v) / ((d4 - d3v) + (d5 - d6)), d3_sub(c, b)))));
  const double den = va + vb + vc;
  if (!(fabs(den) > 0)) /* degenerate triangle: its edges decide */
    return min2(min2(segment_segment_distance(p, p, a, b), segment_segment_distance(p, p, b, c)),
                segment_segment_distance(p, p, c, a));
  const double v = vb / den, w = vc / den;
  return d3_norm(d3_sub(p, d3_add(d3_add(a, d3_scale(v, ab)), d3_scale(w, ac))));
}

FN double triangle_triangle_distance(const D3* t, const D3* u) {
  for (int i = 0; i < 3; ++i) {
    if (segment_crosses_triangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2])) return 0.0;
    if (segment_crosses_triangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2])) return 0.0;
  }
  double d = INFINITY;
  for (int i = 0; i < 3; ++i) {
    d = min2(d, point_triangle_distance(t[i], u[0], u[1], u[2]));
    d = min2(d, point_triangle_distance(u[i], t[0], t[1], t[2]));
    for (int j = 0; j < 3; ++j)
      d = min2(d, segment_segment_distance(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3]));
  }
  return d;
}

/* The fan of the convex polygon p[0..n): fan_count(n) triangles (a point or a segment
 * as one degenerate triangle), triangle k into t. */
FN int fan_count(int n) { return n < 3 ? 1 : n - 2; }
FN void fan_triangle(GLOBAL const double* p, int n, int k, D3* t) {
  t[0] = d3_at(p);
  t[1] = d3_at(p + 3 * (n < 3 ? n - 1 : k + 1));
  t[2] = d3_at(p + 3 * (n < 3 ? n - 1 : k + 2));
}

/* ---- Distance of two small convex hulls in linear time: GJK ---- */

/* Gilbert, Johnson and Keerthi 1988 find the closest points of the hulls' Minkowski
 * difference; the certified lower bound is not GJK's estimate but the gap between the
 * two sets' projections on its last direction, which bounds the distance from below
 * for any direction: a GJK that stalls costs tightness, never correctness. */
typedef struct {
  double lower; /* the projections' gap on the best direction: <= the distance (to rounding) */
  double upper; /* the distance of two points of the hulls: >= the distance */
} HullGap;

#define GJK_MAX_STEPS 48

/* The point of the simplex y[0..n) (n <= 4) nearest the origin, by Johnson's
 * sub-algorithm in its plain form: every face of the simplex whose affine hull's
 * nearest point lies inside it (all barycentric weights > 0) is a candidate, and the
 * nearest candidate is the answer. The simplex shrinks to that face. */
FN D3 nearest_on_simplex(D3* y, int* count) {
  const int n = *count;
  D3 best = y[0];
  int best_mask = 1;
  double best_d = d3_dot(y[0], y[0]);
  for (int mask = 1; mask < (1 << n); ++mask) {
    int idx[4] = {0, 0, 0, 0}, k = 0;
    for (int i = 0; i < n; ++i)
      if (mask >> i & 1) idx[k++] = i;
    D3 v;
    if (k == 1) {
      v = y[idx[0]];
    } else {
      /* v = y0 + sum mu_i e_i with e_i = y_i - y0, from the Gram system G mu = -E^T y0. */
      const D3 y0 = y[idx[0]];
      D3 e[3];
      for (int i = 1; i < k; ++i) e[i - 1] = d3_sub(y[idx[i]], y0);
      const int m = k - 1;
      double G[3][3], r[3], mu[3] = {0, 0, 0};
      for (int i = 0; i < m; ++i) {
        r[i] = -d3_dot(e[i], y0);
        for (int j = 0; j < m; ++j) G[i][j] = d3_dot(e[i], e[j]);
      }
      double det;
      if (m == 1) {
        det = G[0][0];
        if (!(det > 0)) continue;
        mu[0] = r[0] / det;
      } else if (m == 2) {
        det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
        if (!(det > 1e-24 * G[0][0] * G[1][1])) continue; /* degenerate: its edges stand in */
        mu[0] = (r[0] * G[1][1] - G[0][1] * r[1]) / det;
        mu[1] = (G[0][0] * r[1] - G[1][0] * r[0]) / det;
      } else {
        const double c00 = G[1][1] * G[2][2] - G[1][2] * G[2][1], c01 = G[1][2] * G[2][0] - G[1][0] * G[2][2],
                     c02 = G[1][0] * G[2][1] - G[1][1] * G[2][0];
        det = G[0][0] * c00 + G[0][1] * c01 + G[0][2] * c02;
        if (!(det > 1e-24 * G[0][0] * G[1][1] * G[2][2])) continue;
        /* Cramer's rule on the symmetric 3x3 system: column `col` replaced by r. */
        for (int col = 0; col < 3; ++col) {
          double M[3][3];
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M[i][j] = j == col ? r[i] : G[i][j];
          mu[col] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                     M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                     M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
        }
      }
      double l0 = 1;
      int inside = 1;
      for (int i = 0; i < m; ++i) {
        l0 -= mu[i];
        inside = inside && mu[i] > 0;
      }
      if (!inside || !(l0 > 0)) continue;
      v = y0;
      for (int i = 0; i < m; ++i) v = d3_add(v, d3_scale(mu[i], e[i]));
    }
    const double d = d3_dot(v, v);
    if (d < best_d) {
      best_d = d;
      best = v;
      best_mask = mask;
    }
  }
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (best_mask >> i & 1) y[k++] = y[i];
  *count = k;
  return best;
}

/* a[0..na) and b[0..nb), na, nb >= 1. Stops once upper - lower <= tol, once lower
 * reaches `enough` (a caller that prunes above it needs no more), or after a few dozen
 * steps: the gap found so far. */
FN HullGap convex_gap(GLOBAL const double* a, int na, GLOBAL const double* b, int nb, double tol, double enough) {
  HullGap out;
  D3 y[4];
  y[0] = d3_sub(d3_at(a), d3_at(b));
  int n = 1;
  D3 v = y[0];
  out.upper = d3_norm(v);
  out.lower = 0;
  for (int step = 0; step < GJK_MAX_STEPS; ++step) {
    const double len = d3_norm(v);
    out.upper = min2(out.upper, len);
    if (!(len > 0)) { /* the hulls meet */
      out.lower = out.upper = 0;
      return out;
    }
    /* Support of A - B against v: A's lowest point and B's highest along v. */
    int ia = 0, ib = 0;
    double lo_a = d3_dot(v, d3_at(a)), hi_b = d3_dot(v, d3_at(b));
    for (int i = 1; i < na; ++i) {
      const double x = d3_dot(v, d3_at(a + 3 * i));
      if (x < lo_a) { lo_a = x; ia = i; }
    }
    for (int i = 1; i < nb; ++i) {
      const double x = d3_dot(v, d3_at(b + 3 * i));
      if (x > hi_b) { hi_b = x; ib = i; }
    }
    /* The sets' projections on v / |v| are apart by this: a lower bound whatever v is. */
    out.lower = max2(out.lower, (lo_a - hi_b) / len);
    if (out.upper - out.lower <= tol || out.lower >= enough) break;
    const D3 w = d3_sub(d3_at(a + 3 * ia), d3_at(b + 3 * ib));
    int seen = 0; /* no new support point: v is as near as this direction finds */
    for (int i = 0; i < n; ++i) seen = seen || (y[i].x == w.x && y[i].y == w.y && y[i].z == w.z);
    if (seen || n == 4) break;
    y[n++] = w;
    v = nearest_on_simplex(y, &n);
    /* A full tetrahedron holds the origin: the hulls meet, to the rounding of a nearly
     * flat one (0 is a lower bound in any case). */
    if (n == 4) {
      out.lower = out.upper = 0;
      return out;
    }
  }
  out.lower = max2(out.lower, 0.0);
  return out;
}

/* ---- A patch pair's lower bound ---- */

/* One patch of a refinement (query/refinement/patch.h Patch), flattened: the same layout in C++
 * and OpenCL C (doubles first). */
typedef struct {
  double corner[12];      /* (s0,t0), (s1,t0), (s0,t1), (s1,t1), placed */
  double lo[3], hi[3];    /* the corners' box grown by k */
  double k;               /* |S - L| <= k on the patch (L: its two triangles) */
  double k_axis[3];       /* the same per axis of its body's frame */
  double radius;          /* the trim clip's allowance; 0 without a clip */
  int has_frame;          /* 0: a query point (k is 0, no body axes) */
  int clipped;            /* its pieces are its trim clip's (0 of them: no point of the face) */
  int piece0, npieces;    /* its pieces end at ends[piece0 .. piece0 + npieces) */
  int point0;             /* its first piece starts at points[3 point0] */
  int face;               /* its face in its body's model, -1 for a query point */
} PatchRecord;

/* A face's elementary surface (clearance::Analytic, the same kinds in the same order),
 * placed in the world. */
#define SURFACE_NONE 0
#define SURFACE_PLANE 1
#define SURFACE_CYLINDER 2
#define SURFACE_SPHERE 3
#define SURFACE_CONE 4
#define SURFACE_TORUS 5
typedef struct {
  double origin[3]; /* plane: a point of it; cylinder: of its axis; sphere, torus: the centre; cone: the apex */
  double axis[3];   /* unit: the plane's normal, the axis of a cylinder, cone or torus */
  double radius, minor, angle;
  int kind, nappe;
} SurfaceRecord;

/* What every pair of one launch shares. */
typedef struct {
  double frame_a[9], frame_b[9]; /* each side's rotation, row-major: its body's axes in the world */
  double margin;                 /* the rounding of the double geometry behind a bound */
  double cutoff;                 /* pairs above it go: their bound need not be known closer */
  double settles;                /* a bound at it settles the pair: the refinement goes no further */
  int surfaces;                  /* both sides have elementary faces: the patches' floors count */
} PatchPairArgs;

/* Piece j of patch p: its first point and its vertex count. */
FN GLOBAL const double* patch_piece(GLOBAL const PatchRecord* p, GLOBAL const int* ends, GLOBAL const double* points,
                                    int j, int* count) {
  const int begin = j == 0 ? p->point0 : ends[p->piece0 + j - 1];
  *count = ends[p->piece0 + j] - begin;
  return points + 3 * begin;
}

FN D3 patch_corner(GLOBAL const PatchRecord* p, int i) { return d3_at(p->corner + 3 * i); }

/* Both patches projected on direction n (unit): a patch lies within its corners' hull
 * grown by K_axis along its body's axes (column j of the rotation is axis j); the gap
 * between the two intervals bounds the distance from below (separating axis). */
FN void projected_interval(GLOBAL const PatchRecord* p, const double* m, D3 n, double* lo, double* hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (int i = 0; i < 4; ++i) {
    const double x = d3_dot(n, patch_corner(p, i));
    *lo = min2(*lo, x);
    *hi = max2(*hi, x);
  }
  double r = p->k;
  if (p->has_frame)
    r = fabs(n.x * m[0] + n.y * m[3] + n.z * m[6]) * p->k_axis[0] +
        fabs(n.x * m[1] + n.y * m[4] + n.z * m[7]) * p->k_axis[1] +
        fabs(n.x * m[2] + n.y * m[5] + n.z * m[8]) * p->k_axis[2];
  *lo -= r;
  *hi += r;
}

FN double projected_gap(GLOBAL const PatchRecord* a, const double* ma, GLOBAL const PatchRecord* b, const double* mb,
                        D3 n) {
  double alo, ahi, blo, bhi;
  projected_interval(a, ma, n, &alo, &ahi);
  projected_interval(b, mb, n, &blo, &bhi);
  return max2(max2(0.0, alo - bhi), blo - ahi);
}

/* How far a patch's quad is from flat: the most its corners' hull strays from its triangles. */
FN double patch_twist(GLOBAL const PatchRecord* p) {
  const D3 d = d3_sub(d3_scale(0.5, d3_add(patch_corner(p, 1), patch_corner(p, 2))),
                      d3_scale(0.5, d3_add(patch_corner(p, 0), patch_corner(p, 3))));
  return d3_norm(d);
}

/* A patch's two triangles as its corners: (c0, c1, c3) and (c0, c3, c2), the leaf
 * kernels' diagonal, which the surface deviation bound K refers to. */
FN int patch_triangle_corner(int triangle, int k) {
  const int corner[2][3] = {{0, 1, 3}, {0, 3, 2}};
  return corner[triangle][k];
}

FN void patch_triangles(GLOBAL const PatchRecord* p, D3 t[2][3]) {
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) t[i][k] = patch_corner(p, patch_triangle_corner(i, k));
}

/* The distance of the patches' corner boxes (grown by K). */
FN double corner_box_gap(GLOBAL const PatchRecord* a, GLOBAL const PatchRecord* b) {
  const D3 gap = d3(max2(max2(0.0, a->lo[0] - b->hi[0]), b->lo[0] - a->hi[0]),
                    max2(max2(0.0, a->lo[1] - b->hi[1]), b->lo[1] - a->hi[1]),
                    max2(max2(0.0, a->lo[2] - b->hi[2]), b->lo[2] - a->hi[2]));
  return d3_norm(gap);
}

/* Separating axes: the centres' direction first (it parts most pairs of tilted cells,
 * whose boxes overlap), then both bodies' frames (flat faces stay flat there). `best`
 * raised by each axis's gap in turn, until it exceeds the cutoff (by the margin). */
FN double separating_axes_bound(GLOBAL const PatchRecord* a, GLOBAL const PatchRecord* b, const PatchPairArgs* args,
                                double best) {
  const double margin = args->margin, cutoff = args->cutoff;
  D3 ca = d3(0, 0, 0), cb = d3(0, 0, 0);
  for (int i = 0; i < 4; ++i) {
    ca = d3_add(ca, d3_scale(0.25, patch_corner(a, i)));
    cb = d3_add(cb, d3_scale(0.25, patch_corner(b, i)));
  }
  D3 axes[7];
  int naxes = 0;
  const D3 d = d3_sub(cb, ca);
  if (d3_norm(d) > 0) axes[naxes++] = d3_scale(1.0 / d3_norm(d), d);
  for (int j = 0; j < 3; ++j)
    if (a->has_frame) axes[naxes++] = d3(args->frame_a[j], args->frame_a[3 + j], args->frame_a[6 + j]);
  for (int j = 0; j < 3; ++j)
    if (b->has_frame) axes[naxes++] = d3(args->frame_b[j], args->frame_b[3 + j], args->frame_b[6 + j]);
  for (int k = 0; k < naxes; ++k) {
    best = max2(best, projected_gap(a, args->frame_a, b, args->frame_b, axes[k]));
    if (best - margin > cutoff) break;
  }
  return best;
}

/* Two boundary patches' pieces' least distance (pieces inside the trims): each piece
 * pair's from their hulls in linear time, to a hair of the scene's rounding; where
 * that does not converge, from their fans' triangles. A piece pair at `prune_at` or
 * beyond needs its gap known no closer. */
FN double clipped_pieces_distance(GLOBAL const PatchRecord* a, GLOBAL const int* ends_a,
                                  GLOBAL const double* points_a, GLOBAL const PatchRecord* b,
                                  GLOBAL const int* ends_b, GLOBAL const double* points_b, double hair,
                                  double prune_at) {
  double clipped = INFINITY;
  for (int i = 0; i < a->npieces; ++i) {
    int nx;
    GLOBAL const double* x = patch_piece(a, ends_a, points_a, i, &nx);
    for (int j = 0; j < b->npieces; ++j) {
      int ny;
      GLOBAL const double* y = patch_piece(b, ends_b, points_b, j, &ny);
      const HullGap g = convex_gap(x, nx, y, ny, hair, prune_at);
      if (g.lower >= clipped) continue;
      if (g.upper - g.lower <= hair || g.lower >= prune_at) {
        clipped = g.lower;
        continue;
      }
      for (int s = 0; s < fan_count(nx); ++s) {
        D3 tx[3];
        fan_triangle(x, nx, s, tx);
        for (int t = 0; t < fan_count(ny); ++t) {
          D3 ty[3];
          fan_triangle(y, ny, t, ty);
          clipped = min2(clipped, triangle_triangle_distance(tx, ty));
        }
      }
    }
  }
  return clipped;
}

/* Boundary patches: the bound over their pieces inside the trims, straight away.
 * The whole triangles' bound (at most the clips' radius below it) settled 4% of the
 * pairs that reach here on wrenchnut, at four triangle pairs each, while the pieces
 * took 2.6 hull distances a pair. */
FN double boundary_pair_lower(GLOBAL const PatchRecord* a, GLOBAL const int* ends_a, GLOBAL const double* points_a,
                              GLOBAL const PatchRecord* b, GLOBAL const int* ends_b, GLOBAL const double* points_b,
                              const PatchPairArgs* args, double best, double hair) {
  const double margin = args->margin, cutoff = args->cutoff;
  if ((a->clipped && a->npieces == 0) || (b->clipped && b->npieces == 0)) return INFINITY;
  const double ra = a->k + a->radius, rb = b->k + b->radius;
  /* A piece pair this far apart cannot keep the pair below the cutoff: its gap need
   * not be known closer (most boundary pairs go, after a step or two). */
  const double prune_at = cutoff + ra + rb + margin;
  const double clipped = clipped_pieces_distance(a, ends_a, points_a, b, ends_b, points_b, hair, prune_at);
  return max2(0.0, max2(best, clipped - ra - rb) - margin);
}

/* Patches inside their trims: the hull of a patch's corners holds both its triangles:
 * the hulls' gap (GJK, a fraction of four triangle pairs' cost) bounds them from below.
 * The triangles themselves only where they could still settle the pair: near
 * `enough`, by the patches' K and their twist. */
FN double interior_pair_lower(GLOBAL const PatchRecord* a, GLOBAL const PatchRecord* b, const PatchPairArgs* args,
                              double best, double hair, double enough) {
  const double margin = args->margin, cutoff = args->cutoff;
  const HullGap hull = convex_gap(a->corner, 4, b->corner, 4, hair, cutoff + a->k + b->k + margin);
  best = max2(best, hull.lower - a->k - b->k);
  if (best - margin >= enough) return best - margin;
  if (best + patch_twist(a) + patch_twist(b) + a->k + b->k < enough) return max2(0.0, best - margin);
  D3 ta[2][3], tb[2][3];
  patch_triangles(a, ta);
  patch_triangles(b, tb);
  double tri = INFINITY;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) tri = min2(tri, triangle_triangle_distance(ta[i], tb[j]));
  best = max2(best, tri - a->k - b->k);
  return max2(0.0, best - margin);
}

/* Certified lower bound of the distance between the surfaces of patches a and b:
 * max(distance of their enlarged corner boxes, separating axes, and then for boundary
 * patches the distance of their pieces inside the trims less K and the trims'
 * allowance, for the others their corners' hulls' and triangles' distance less both
 * K; 0), less the rounding margin. Pairs whose cheaper bounds already exceed the
 * cutoff skip the rest; a bound at `enough` settles a pair for the caller, so the
 * cheaper bounds that reach it, or that fall far short of it, come back without the
 * triangles'. */
FN double patch_pair_lower(GLOBAL const PatchRecord* a, GLOBAL const int* ends_a, GLOBAL const double* points_a,
                           GLOBAL const PatchRecord* b, GLOBAL const int* ends_b, GLOBAL const double* points_b,
                           const PatchPairArgs* args) {
  const double margin = args->margin, cutoff = args->cutoff, enough = min2(args->settles, cutoff);
  double best = corner_box_gap(a, b);
  /* Above the cutoff already: the pair goes, whatever its triangles say. */
  if (best - margin > cutoff) return best - margin;
  best = separating_axes_bound(a, b, args, best);
  if (best - margin > cutoff) return best - margin;
  const double hair = 100 * margin;
  if (a->clipped || b->clipped) return boundary_pair_lower(a, ends_a, points_a, b, ends_b, points_b, args, best, hair);
  return interior_pair_lower(a, b, args, best, hair, enough);
}

/* ---- Floors against a whole elementary surface (query/bounds/continuum.h) ---- */

FN double to_line(D3 p, D3 o, D3 d) { return d3_norm(d3_cross(d3_sub(p, o), d)); }

/* A cone's signed offset across its generators at distance rho from the axis and height
 * z above the apex (half angle `angle`, nappe +-1): 1-Lipschitz, 0 on the face's nappe. */
FN double cone_offset(double angle, int nappe, double rho, double z) {
  return rho * cos(angle) - nappe * z * sin(angle);
}

/* A point's distance to the whole surface: a lower bound of its distance to any face on
 * it (a point at a sphere's centre, on a cylinder's axis). */
FN double surface_point_floor(GLOBAL const SurfaceRecord* a, D3 p) {
  const D3 o = d3_at(a->origin), n = d3_at(a->axis);
  double d = 0;
  if (a->kind == SURFACE_PLANE) {
    d = fabs(d3_dot(n, d3_sub(p, o)));
  } else if (a->kind == SURFACE_CYLINDER) {
    d = fabs(to_line(p, o, n) - a->radius);
  } else if (a->kind == SURFACE_SPHERE) {
    d = fabs(d3_norm(d3_sub(p, o)) - a->radius);
  } else if (a->kind == SURFACE_TORUS) { /* distance to the core circle, less the minor radius */
    const double z = d3_dot(n, d3_sub(p, o)), rho = to_line(p, o, n);
    d = fabs(hypot(rho - a->radius, z) - a->minor);
  } else if (a->kind == SURFACE_CONE) { /* the 1-Lipschitz offset across the generators, 0 on the face's nappe */
    const double z = d3_dot(n, d3_sub(p, o)), rho = to_line(p, o, n);
    d = fabs(cone_offset(a->angle, a->nappe, rho, z));
  } else {
    return 0.0;
  }
  return d * (1 - 1e-12);
}

/* A triangle's (three points; a degenerate one for a segment or a point) least distance
 * to the whole surface, from the range of the surface's 1-Lipschitz distance function
 * over it (the distance to a cylinder's axis, to a sphere's centre, the height above a
 * plane); 0 for other kinds. */
FN double surface_triangle_floor(GLOBAL const SurfaceRecord* a, const D3* tri) {
  if (a->kind != SURFACE_PLANE && a->kind != SURFACE_CYLINDER && a->kind != SURFACE_SPHERE) return 0.0;
  const D3 o = d3_at(a->origin), n = d3_at(a->axis);
  double lo = 0, hi = 0; /* the range of the distance function over the triangle */
  if (a->kind == SURFACE_PLANE) {
    double h[3];
    for (int k = 0; k < 3; ++k) h[k] = d3_dot(n, d3_sub(tri[k], o));
    const double hmin = min2(min2(h[0], h[1]), h[2]), hmax = max2(max2(h[0], h[1]), h[2]);
    return (hmin > 0 ? hmin : hmax < 0 ? -hmax : 0.0) * (1 - 1e-12);
  }
  if (a->kind == SURFACE_SPHERE) {
    lo = point_triangle_distance(o, tri[0], tri[1], tri[2]);
    for (int k = 0; k < 3; ++k) hi = max2(hi, d3_norm(d3_sub(tri[k], o)));
  } else { /* cylinder: the triangle seen along the axis, against the axis' point */
    D3 q[3];
    for (int k = 0; k < 3; ++k) {
      const D3 w = d3_sub(tri[k], o);
      q[k] = d3_sub(w, d3_scale(d3_dot(w, n), n));
      hi = max2(hi, d3_norm(q[k]));
    }
    /* The axis' point inside the projected triangle: r reaches 0 there. */
    const double s0 = d3_dot(d3_cross(q[0], q[1]), n), s1 = d3_dot(d3_cross(q[1], q[2]), n),
                 s2 = d3_dot(d3_cross(q[2], q[0]), n);
    const int inside = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
    lo = inside ? 0.0 : INFINITY;
    const D3 zero = d3(0, 0, 0);
    for (int k = 0; k < 3 && lo > 0; ++k) lo = min2(lo, segment_segment_distance(zero, zero, q[k], q[(k + 1) % 3]));
  }
  const double d = lo > a->radius ? lo - a->radius : hi < a->radius ? a->radius - hi : 0.0;
  return d * (1 - 1e-12);
}

/* A lower bound of the distance from patch p's surface to the whole surface s: the
 * least triangle floor over its pieces, less K and the trims' allowance; 0 when s is
 * not a plane, cylinder or sphere. The floor is at most the distance of any point of
 * the pieces (a hair of rounding apart): where one lies within `needed`, a caller with
 * no use for a floor at or below that saves the scan (0 comes back). */
FN double patch_surface_floor(GLOBAL const PatchRecord* p, GLOBAL const int* ends, GLOBAL const double* points,
                              GLOBAL const SurfaceRecord* s, double needed) {
  if (s->kind == SURFACE_NONE) return 0.0;
  const double grow = p->k + p->radius;
  if (needed > -INFINITY && p->npieces > 0 &&
      surface_point_floor(s, d3_at(points + 3 * p->point0)) * (1 + 1e-9) - grow <= needed)
    return 0.0;
  double low = INFINITY;
  for (int i = 0; i < p->npieces; ++i) {
    int n;
    GLOBAL const double* x = patch_piece(p, ends, points, i, &n);
    for (int t = 0; t < fan_count(n); ++t) {
      D3 tri[3];
      fan_triangle(x, n, t, tri);
      low = min2(low, surface_triangle_floor(s, tri));
    }
  }
  if (!isfinite(low)) return 0.0; /* no piece: the pair's other bounds say so */
  return max2(0.0, low - grow);
}

/* ---- The refinement's bound of a pair ---- */

/* Its face pair's floor (a continuum's, query/bounds/face_pair_floors.h) when that settles it,
 * else the best of that, the patches' bound and, where that does not settle it, each
 * patch's floor against the other face's whole elementary surface (one at or below the
 * patches' bound raises nothing; one that raises it without settling the pair still
 * counts: it settles the pair's children once `upper` drops). */
FN double patch_pair_bound(GLOBAL const PatchRecord* a, GLOBAL const int* ends_a, GLOBAL const double* points_a,
                           GLOBAL const SurfaceRecord* surfaces_a, GLOBAL const PatchRecord* b,
                           GLOBAL const int* ends_b, GLOBAL const double* points_b,
                           GLOBAL const SurfaceRecord* surfaces_b, double floor, const PatchPairArgs* args) {
  if (floor > args->settles) return floor;
  const double patches = max2(patch_pair_lower(a, ends_a, points_a, b, ends_b, points_b, args), floor);
  if (!args->surfaces || patches > args->settles) return patches;
  const double need = patches + args->margin;
  double f = 0;
  if (b->face >= 0) f = patch_surface_floor(a, ends_a, points_a, surfaces_b + b->face, need);
  if (a->face >= 0) f = max2(f, patch_surface_floor(b, ends_b, points_b, surfaces_a + a->face, max2(need, f)));
  return max2(patches, f - args->margin);
}

/* Pair i of a launch: patches pairs[2i] of side a and pairs[2i + 1] of side b, whose face
 * pair's floor is floors[i]. */
FN void patch_pair_bound_at(GLOBAL const PatchRecord* ra, GLOBAL const int* ends_a, GLOBAL const double* points_a,
                            GLOBAL const SurfaceRecord* surfaces_a, GLOBAL const PatchRecord* rb,
                            GLOBAL const int* ends_b, GLOBAL const double* points_b,
                            GLOBAL const SurfaceRecord* surfaces_b, GLOBAL const int* pairs,
                            GLOBAL const double* floors, const PatchPairArgs* args, GLOBAL double* out, int i) {
  out[i] = patch_pair_bound(ra + pairs[2 * i], ends_a, points_a, surfaces_a, rb + pairs[2 * i + 1], ends_b, points_b,
                            surfaces_b, floors[i], args);
}

#endif
