// Tensor-product NURBS surfaces in double precision: the one surface type the
// compute layer knows. Evaluation with first and second partial derivatives,
// and per-knot-span bounds of the second derivatives for the surface deviation
// bound K (paper eq. 1-4, docs/ARCHITECTURE.md, "Deviation bound K").
#pragma once

#include <string>
#include <vector>

#include "clearance/vec.h"

namespace clearance {

struct NurbsSurface {
  int degree_u = 0, degree_v = 0;
  int count_u = 0, count_v = 0;          // control points per direction
  std::vector<double> knots_u, knots_v;  // clamped, with multiplicities: count + degree + 1 each
  std::vector<Vec4> poles;               // homogeneous, index i * count_v + j
  bool rational = false;                 // some weight differs from the others

  const Vec4& pole(int i, int j) const { return poles[i * count_v + j]; }
  double u_min() const { return knots_u[degree_u]; }
  double u_max() const { return knots_u[count_u]; }
  double v_min() const { return knots_v[degree_v]; }
  double v_max() const { return knots_v[count_v]; }
};

// Point and partial derivatives of the surface at one (u, v).
struct SurfaceDerivatives {
  Vec3 p, du, dv, duu, duv, dvv;
};

SurfaceDerivatives evaluate_derivatives(const NurbsSurface& s, double u, double v);
Vec3 evaluate(const NurbsSurface& s, double u, double v);

// Bounds of the second partial derivatives over one knot span [u0,u1] x [v0,v1].
// `axis_*` bound each coordinate's magnitude (eq. 1-3, they expand boxes);
// `norm_*` bound the Euclidean norm (what Theorems 1-2 need).
struct SpanBounds {
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  Vec3 axis_uu, axis_uv, axis_vv;
  double norm_uu = 0, norm_uv = 0, norm_vv = 0;
};

// One entry per piece, u-major over a tensor grid of pieces: each non-empty knot
// span is cut into a few pieces (more for rational surfaces, fewer where the face
// has many spans), and each piece keeps the tighter of its own net's bound and its
// span's. Rational surfaces need positive weights: throws std::invalid_argument otherwise.
std::vector<SpanBounds> second_derivative_bounds(const NurbsSurface& s);

// The bounds of each whole non-empty knot span, from its own net (what the pieces improve on).
std::vector<SpanBounds> knot_span_bounds(const NurbsSurface& s);

// The same surface with each non-empty knot span cut into equal pieces (knot insertion).
NurbsSurface split_spans(const NurbsSurface& s, int pieces_u, int pieces_v);

// The same surface with every interior knot at full multiplicity (the degree): each
// non-empty span's own net, poles k - degree .. k, is its Bezier patch.
NurbsSurface bezier_form(const NurbsSurface& s);

// Checks the structural invariants (sizes, knot order, finite numbers,
// positive weights); returns an empty string or the first problem found.
std::string validate(const NurbsSurface& s);

}  // namespace clearance
