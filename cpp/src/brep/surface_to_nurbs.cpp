#include "brep/surface_to_nurbs.h"

#include <GeomConvert.hxx>
#include <GeomConvert_ApproxSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <algorithm>
#include <cmath>
#include <random>

#include "clearance/errors.h"

namespace clearance::brep {

namespace {

Handle(Geom_Surface) unwrap(Handle(Geom_Surface) s) {
  while (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
  return s;
}

std::vector<double> flat_knots(const TColStd_Array1OfReal& knots, const TColStd_Array1OfInteger& mults) {
  std::vector<double> out;
  for (int i = knots.Lower(); i <= knots.Upper(); ++i)
    for (int m = 0; m < mults(i); ++m) out.push_back(knots(i));
  return out;
}

NurbsSurface from_bspline(const Handle(Geom_BSplineSurface)& b) {
  NurbsSurface s;
  s.degree_u = b->UDegree();
  s.degree_v = b->VDegree();
  s.count_u = b->NbUPoles();
  s.count_v = b->NbVPoles();
  TColStd_Array1OfReal ku(1, b->NbUKnots()), kv(1, b->NbVKnots());
  TColStd_Array1OfInteger mu(1, b->NbUKnots()), mv(1, b->NbVKnots());
  b->UKnots(ku); b->UMultiplicities(mu);
  b->VKnots(kv); b->VMultiplicities(mv);
  s.knots_u = flat_knots(ku, mu);
  s.knots_v = flat_knots(kv, mv);
  s.poles.resize(size_t(s.count_u) * s.count_v);
  // Read weights only from rational surfaces: OCCT 7.6's SetUNotPeriodic leaves
  // a non-rational surface with an all-zero weight table.
  const bool weighted = b->IsURational() || b->IsVRational();
  const double w_first = weighted ? b->Weight(1, 1) : 1.0;
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) {
      const gp_Pnt p = b->Pole(i + 1, j + 1);
      const double w = weighted ? b->Weight(i + 1, j + 1) : 1.0;
      s.poles[size_t(i) * s.count_v + j] = {w * p.X(), w * p.Y(), w * p.Z(), w};
      if (w != w_first) s.rational = true;
    }
  return s;
}

// Original surface at the original parameters, in the same frame as the NURBS.
gp_Pnt original(const Handle(Geom_Surface)& surface, double u, double v) { return surface->Value(u, v); }

double gap(const Vec3& a, const gp_Pnt& b) { return std::hypot(a.x - b.X(), a.y - b.Y(), a.z - b.Z()); }

// Chooses, per knot span of one direction, the law (affine or half-angle) that
// reproduces the original surface along that direction. Samples lie on the
// other direction's breakpoints, where both laws are the identity; several of
// them, since one may be degenerate (a pole of a sphere or a revolution).
ParamMap1D fit_direction(const Handle(Geom_Surface)& surface, const NurbsSurface& s, bool along_u,
                         double tolerance, bool& exact) {
  const auto& knots = along_u ? s.knots_u : s.knots_v;
  const int degree = along_u ? s.degree_u : s.degree_v, count = along_u ? s.count_u : s.count_v;
  const auto& other = along_u ? s.knots_v : s.knots_u;
  const int odeg = along_u ? s.degree_v : s.degree_u, ocount = along_u ? s.count_v : s.count_u;
  std::vector<double> fixed(other.begin() + odeg, other.begin() + ocount + 1);
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  constexpr size_t kMaxFixed = 9;
  if (fixed.size() > kMaxFixed) {
    std::vector<double> some;
    for (size_t i = 0; i < kMaxFixed; ++i) some.push_back(fixed[i * (fixed.size() - 1) / (kMaxFixed - 1)]);
    fixed = some;
  }

  ParamMap1D map;
  bool all_affine = true;
  for (int k = degree; k < count; ++k) {
    if (!(knots[k] < knots[k + 1])) continue;
    auto error_of = [&](const ParamSpan& sp) {
      const ParamMap1D one{{sp}};
      double err = 0;
      for (double f : {0.13, 0.31, 0.5, 0.77, 0.94})
        for (double o : fixed) {
          const double a = sp.s0 + f * (sp.s1 - sp.s0), b = one.to_original(a);
          const Vec3 ours = along_u ? evaluate(s, a, o) : evaluate(s, o, a);
          err = std::max(err, gap(ours, along_u ? original(surface, b, o) : original(surface, o, b)));
        }
      return err;
    };
    // Affine first: it is what B-spline, Bezier and planar faces keep.
    ParamSpan sp{knots[k], knots[k + 1], knots[k], knots[k + 1], ParamLaw::affine};
    const double affine_err = error_of(sp);
    if (affine_err > tolerance) {
      ParamSpan arc = sp;
      arc.law = ParamLaw::half_angle;
      const double arc_err = error_of(arc);
      if (arc_err < affine_err) sp = arc;
      if (std::min(arc_err, affine_err) > tolerance) exact = false;
    }
    if (sp.law != ParamLaw::affine) all_affine = false;
    map.spans.push_back(sp);
  }
  if (all_affine) map.spans.clear();  // identity: breakpoints are kept, so affine spans are too
  return map;
}

}  // namespace

std::string surface_type_name(const Handle(Geom_Surface)& surface) {
  const Handle(Geom_Surface) s = unwrap(surface);
  if (s->IsKind(STANDARD_TYPE(Geom_Plane))) return "Plane";
  if (s->IsKind(STANDARD_TYPE(Geom_CylindricalSurface))) return "Cylinder";
  if (s->IsKind(STANDARD_TYPE(Geom_ConicalSurface))) return "Cone";
  if (s->IsKind(STANDARD_TYPE(Geom_SphericalSurface))) return "Sphere";
  if (s->IsKind(STANDARD_TYPE(Geom_ToroidalSurface))) return "Torus";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfRevolution))) return "Revolution";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfLinearExtrusion))) return "Extrusion";
  if (s->IsKind(STANDARD_TYPE(Geom_OffsetSurface))) return "Offset";
  if (s->IsKind(STANDARD_TYPE(Geom_BezierSurface))) return "Bezier";
  if (s->IsKind(STANDARD_TYPE(Geom_BSplineSurface))) return "BSpline";
  return s->DynamicType()->Name();
}

ConvertedSurface surface_to_nurbs(const Handle(Geom_Surface)& surface, double u0, double u1,
                                  double v0, double v1, double tolerance) {
  for (double x : {u0, u1, v0, v1})
    if (!std::isfinite(x)) throw InputError("face has unbounded or NaN parameter bounds");
  // Stay inside the natural domain of bounded, non-periodic directions (pcurves may overshoot).
  double U1, U2, V1, V2;
  const Handle(Geom_Surface) basis = unwrap(surface);
  basis->Bounds(U1, U2, V1, V2);
  if (!basis->IsUPeriodic()) { u0 = std::max(u0, U1); u1 = std::min(u1, U2); }
  else u1 = std::min(u1, u0 + basis->UPeriod());
  if (!basis->IsVPeriodic()) { v0 = std::max(v0, V1); v1 = std::min(v1, V2); }
  else v1 = std::min(v1, v0 + basis->VPeriod());
  if (!(u1 > u0) || !(v1 > v0)) throw InputError("face has an empty parameter domain (degenerate face)");

  // Freeform surfaces are converted whole (the trims cull the rest): cutting
  // them with Segment snaps the cut to nearby knots and moves the surface when
  // knots lie closer than OCCT's parametric tolerance.
  const bool freeform = basis->IsKind(STANDARD_TYPE(Geom_BSplineSurface)) || basis->IsKind(STANDARD_TYPE(Geom_BezierSurface));
  const bool inside_natural = (!basis->IsUPeriodic() || (u0 >= U1 && u1 <= U2)) &&
                              (!basis->IsVPeriodic() || (v0 >= V1 && v1 <= V2));
  Handle(Geom_Surface) source = basis;
  if (!freeform || !inside_natural) source = new Geom_RectangularTrimmedSurface(basis, u0, u1, v0, v1);

  Handle(Geom_BSplineSurface) b;
  if (basis->IsKind(STANDARD_TYPE(Geom_OffsetSurface)) &&
      Handle(Geom_OffsetSurface)::DownCast(basis)->Surface().IsNull()) {
    // An offset of a freeform surface has no exact NURBS form: approximate it
    // tightly and let the measured deviation say how close it is.
    GeomConvert_ApproxSurface approx(source, tolerance, GeomAbs_C2, GeomAbs_C2, 9, 9, 200, 1);
    if (!approx.HasResult()) throw InputError("offset surface could not be approximated by NURBS");
    b = approx.Surface();
  } else {
    b = GeomConvert::SurfaceToBSplineSurface(source);
  }
  if (b->IsUPeriodic()) b->SetUNotPeriodic();
  if (b->IsVPeriodic()) b->SetVNotPeriodic();

  ConvertedSurface out;
  out.nurbs = from_bspline(b);
  // Trimming a periodic surface moves the range into its first period; shift
  // the knots back by whole periods so that our parameters meet the pcurves'.
  auto realign = [](std::vector<double>& knots, double first, double wanted, double period) {
    const double k = std::round((wanted - first) / period);
    if (k != 0) for (double& x : knots) x += k * period;
  };
  if (source != basis && basis->IsUPeriodic()) realign(out.nurbs.knots_u, out.nurbs.u_min(), u0, basis->UPeriod());
  if (source != basis && basis->IsVPeriodic()) realign(out.nurbs.knots_v, out.nurbs.v_min(), v0, basis->VPeriod());
  const std::string problem = validate(out.nurbs);
  if (!problem.empty()) throw InputError("converted surface is invalid: " + problem);
  bool exact = true;
  out.map.u = fit_direction(surface, out.nurbs, true, tolerance, exact);
  out.map.v = fit_direction(surface, out.nurbs, false, tolerance, exact);
  out.map.exact = exact;
  out.deviation = measure_deviation(surface, out.nurbs, out.map);
  return out;
}

double measure_deviation(const Handle(Geom_Surface)& surface, const NurbsSurface& s, const ParamMap& map) {
  const double a0 = s.u_min(), a1 = s.u_max(), b0 = s.v_min(), b1 = s.v_max();
  double dev = 0;
  auto probe = [&](double a, double b) {
    const Vec2 uv = map.to_original({a, b});
    dev = std::max(dev, gap(evaluate(s, a, b), original(surface, uv.x, uv.y)));
  };
  constexpr int kGrid = 12, kRandom = 100;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) probe(a0 + (a1 - a0) * i / kGrid, b0 + (b1 - b0) * j / kGrid);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ru(a0, a1), rv(b0, b1);
  for (int i = 0; i < kRandom; ++i) probe(ru(rng), rv(rng));
  return dev;
}

}  // namespace clearance::brep
