// B-spline basis functions and their derivatives (Piegl & Tiller, A2.1 and A2.3).
#pragma once

#include <vector>

namespace clearance::nurbs {

// The knot span index k with knots[k] <= x < knots[k+1], clamped to the last
// non-empty span at the right end of the domain.
int find_span(const std::vector<double>& knots, int degree, int count, double x);

// ders[d][r] = d-th derivative of N_{span-degree+r, degree} at x, d = 0..order.
// `ders` must hold (order + 1) rows of (degree + 1) values.
void basis_derivatives(const std::vector<double>& knots, int degree, int span, double x,
                       int order, double ders[][16]);

constexpr int kMaxDegree = 15;  // fixed-size work arrays; OCCT's own limit is 25, CAD data stays below 15

}  // namespace clearance::nurbs
