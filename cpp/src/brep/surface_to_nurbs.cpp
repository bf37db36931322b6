#include "brep/surface_to_nurbs.h"

#include <Convert_ConeToBSplineSurface.hxx>
#include <Convert_CylinderToBSplineSurface.hxx>
#include <Convert_SphereToBSplineSurface.hxx>
#include <Convert_TorusToBSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <GeomConvert_ApproxCurve.hxx>
#include <GeomConvert_ApproxSurface.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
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
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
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
    // Affine first: it is what B-spline, Bezier and planar faces keep; then the
    // arcs of circles and of hyperbolas.
    ParamSpan sp{knots[k], knots[k + 1], knots[k], knots[k + 1], ParamLaw::affine};
    double err = error_of(sp);
    for (ParamLaw law : {ParamLaw::half_angle, ParamLaw::hyperbolic}) {
      if (!(err > tolerance)) break;
      ParamSpan arc = sp;
      arc.law = law;
      const double arc_err = error_of(arc);
      if (arc_err < err) { sp = arc; err = arc_err; }
    }
    if (!(err <= tolerance)) exact = false;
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

namespace {

Handle(Geom_Curve) unwrap(Handle(Geom_Curve) c) {
  while (auto t = Handle(Geom_TrimmedCurve)::DownCast(c)) c = t->BasisCurve();
  return c;
}

// Surfaces OCCT's exact conversion would approximate on its own, with a
// tolerance it does not report: an offset of a freeform surface, and swept
// surfaces of offset curves. We approximate those ourselves, tightly, and say so.
bool is_freeform_offset(const Handle(Geom_Surface)& basis) {
  auto o = Handle(Geom_OffsetSurface)::DownCast(basis);
  return !o.IsNull() && o->Surface().IsNull();
}

// The swept surface's curve when it is an offset curve (no exact NURBS form), else null.
Handle(Geom_Curve) swept_offset_curve(const Handle(Geom_Surface)& basis) {
  Handle(Geom_Curve) curve;
  if (auto e = Handle(Geom_SurfaceOfLinearExtrusion)::DownCast(basis)) curve = e->BasisCurve();
  if (auto r = Handle(Geom_SurfaceOfRevolution)::DownCast(basis)) curve = r->BasisCurve();
  return !curve.IsNull() && unwrap(curve)->IsKind(STANDARD_TYPE(Geom_OffsetCurve)) ? curve : Handle(Geom_Curve)();
}

// A bound at a periodic direction's seam within rounding of a knot (a scaled
// sphere's u from -4.4e-15): cutting there would make a sliver span of width
// 1e-15, which OCCT's segmentation cannot allocate. Snap it onto the knot.
void snap_to_knots(const Handle(Geom_Surface)& basis, bool along_u, double& a, double& b) {
  auto bs = Handle(Geom_BSplineSurface)::DownCast(basis);
  if (bs.IsNull()) return;
  const int n = along_u ? bs->NbUKnots() : bs->NbVKnots();
  const double period = along_u ? (bs->IsUPeriodic() ? bs->UPeriod() : 0) : (bs->IsVPeriodic() ? bs->VPeriod() : 0);
  const double first = along_u ? bs->UKnot(1) : bs->VKnot(1), last = along_u ? bs->UKnot(n) : bs->VKnot(n);
  const double eps = 1e-9 * std::max(last - first, 1e-300);
  for (double* x : {&a, &b})
    for (int i = 1; i <= n; ++i) {
      const double k = along_u ? bs->UKnot(i) : bs->VKnot(i);
      const double shift = period > 0 ? period * std::round((*x - k) / period) : 0.0;
      if (std::fabs(*x - (k + shift)) <= eps) { *x = k + shift; break; }
    }
}

Handle(Geom_BSplineSurface) from_convert(const Convert_ElementarySurfaceToBSplineSurface& c) {
  TColgp_Array2OfPnt poles(1, c.NbUPoles(), 1, c.NbVPoles());
  TColStd_Array2OfReal weights(1, c.NbUPoles(), 1, c.NbVPoles());
  TColStd_Array1OfReal uk(1, c.NbUKnots()), vk(1, c.NbVKnots());
  TColStd_Array1OfInteger um(1, c.NbUKnots()), vm(1, c.NbVKnots());
  for (int i = 1; i <= c.NbUPoles(); ++i)
    for (int j = 1; j <= c.NbVPoles(); ++j) {
      poles(i, j) = c.Pole(i, j);
      weights(i, j) = c.Weight(i, j);
    }
  for (int i = 1; i <= c.NbUKnots(); ++i) { uk(i) = c.UKnot(i); um(i) = c.UMultiplicity(i); }
  for (int i = 1; i <= c.NbVKnots(); ++i) { vk(i) = c.VKnot(i); vm(i) = c.VMultiplicity(i); }
  return new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, c.UDegree(), c.VDegree(), c.IsUPeriodic(), c.IsVPeriodic());
}

// A cylinder, cone, sphere or torus (or an offset of one, as its equivalent
// surface: what OCCT's conversion converts too) over exactly [u0, u1] x [v0, v1],
// in arcs of at most 150 degrees from u0 (and v0); null for any other surface.
//
// GeomConvert converts a range that closes a period otherwise: it converts the
// whole period from the surface's own seam (u = 0) and cuts the periodic B-spline
// at the range (CheckAndSegment). A range a rounding's worth off the seam, as STEP
// files written by FreeCAD come back (a cone or cylinder whose axis the writer
// turned over: u from -4.1e-13, 2 pi less the file's 6.28318530718), makes a
// sliver span it cannot allocate (NCollection_Array2::Allocate), or keeps a third
// of the period and drops the rest (u from +4e-13); a range from elsewhere (u from
// 1) gives part arcs whose parameter no law maps, and the face is approximated.
// Its conversion of a part range is this one, and the arcs' parameters are
// half-angle laws of u for any frame, left-handed ones (gp_Ax3::Direct() false)
// included.
Handle(Geom_BSplineSurface) elementary_to_bspline(Handle(Geom_Surface) s, double u0, double u1, double v0, double v1) {
  if (auto o = Handle(Geom_OffsetSurface)::DownCast(s)) s = o->Surface();
  if (s.IsNull()) return {};
  if (auto c = Handle(Geom_CylindricalSurface)::DownCast(s))
    return from_convert(Convert_CylinderToBSplineSurface(c->Cylinder(), u0, u1, v0, v1));
  if (auto c = Handle(Geom_ConicalSurface)::DownCast(s))
    return from_convert(Convert_ConeToBSplineSurface(c->Cone(), u0, u1, v0, v1));
  if (auto c = Handle(Geom_SphericalSurface)::DownCast(s))
    return from_convert(Convert_SphereToBSplineSurface(c->Sphere(), u0, u1, v0, v1));
  if (auto c = Handle(Geom_ToroidalSurface)::DownCast(s))
    return from_convert(Convert_TorusToBSplineSurface(c->Torus(), u0, u1, v0, v1));
  return {};
}

ConvertedSurface approximate(const Handle(Geom_Surface)& surface, const Handle(Geom_Surface)& source, double tolerance) {
  // C2 where the surface is (offsets of C1 faces are C0): the approximation fits
  // spans between the creases instead of smoothing over them.
  const GeomAbs_Shape cont = std::min(source->Continuity(), GeomAbs_C2);
  GeomConvert_ApproxSurface approx(source, tolerance, cont, cont, 9, 9, 200, 1);
  if (!approx.HasResult()) throw InputError(surface_type_name(surface) + " surface could not be approximated by NURBS");
  Handle(Geom_BSplineSurface) b = approx.Surface();
  if (b->IsUPeriodic()) b->SetUNotPeriodic();
  if (b->IsVPeriodic()) b->SetVNotPeriodic();
  ConvertedSurface out;
  out.nurbs = from_bspline(b);
  const std::string problem = validate(out.nurbs);
  if (!problem.empty()) throw InputError("approximated surface is invalid: " + problem);
  out.approximated = true;  // the identity map: the approximation keeps the parameters
  out.deviation = std::max(measure_deviation(surface, out.nurbs, out.map, true), approx.MaxError());
  if (!std::isfinite(out.deviation)) throw InputError(surface_type_name(surface) + " surface: its approximation has no finite deviation");
  out.allowance = kAllowanceFactor * out.deviation;
  return out;
}

}  // namespace

ConvertedSurface surface_to_nurbs(const Handle(Geom_Surface)& surface, double u0, double u1,
                                  double v0, double v1, double tolerance) {
  for (double x : {u0, u1, v0, v1})
    if (!std::isfinite(x)) throw InputError("face has unbounded or NaN parameter bounds");
  // Stay inside the natural domain of bounded, non-periodic directions (pcurves may overshoot).
  double U1, U2, V1, V2;
  const Handle(Geom_Surface) basis = unwrap(surface);
  basis->Bounds(U1, U2, V1, V2);
  snap_to_knots(basis, true, u0, u1);
  snap_to_knots(basis, false, v0, v1);
  // Periodic ones: at most one period, to the last double whose distance from the
  // start is not over it (u0 + period may round up by one).
  auto one_period = [](double a, double& b, double period) {
    b = std::min(b, a + period);
    while (b - a > period) b = std::nextafter(b, -INFINITY);
  };
  if (!basis->IsUPeriodic()) { u0 = std::max(u0, U1); u1 = std::min(u1, U2); }
  else one_period(u0, u1, basis->UPeriod());
  if (!basis->IsVPeriodic()) { v0 = std::max(v0, V1); v1 = std::min(v1, V2); }
  else one_period(v0, v1, basis->VPeriod());
  if (!(u1 > u0) || !(v1 > v0)) throw InputError("face has an empty parameter domain (degenerate face)");

  // Freeform surfaces are converted whole (the trims cull the rest): cutting
  // them with Segment snaps the cut to nearby knots and moves the surface when
  // knots lie closer than OCCT's parametric tolerance.
  const bool freeform = basis->IsKind(STANDARD_TYPE(Geom_BSplineSurface)) || basis->IsKind(STANDARD_TYPE(Geom_BezierSurface));
  const bool inside_natural = (!basis->IsUPeriodic() || (u0 >= U1 && u1 <= U2)) &&
                              (!basis->IsVPeriodic() || (v0 >= V1 && v1 <= V2));
  Handle(Geom_Surface) source = basis;
  if (!freeform || !inside_natural) source = new Geom_RectangularTrimmedSurface(basis, u0, u1, v0, v1);
  if (is_freeform_offset(basis)) return approximate(surface, source, tolerance);
  if (const Handle(Geom_Curve) curve = swept_offset_curve(basis); !curve.IsNull()) {
    // The same sweep of the curve approximated in its own parameter (one dimension:
    // tight and reliable), then converted exactly; a sweep moves points rigidly, so
    // the surfaces lie as far apart as the curves do.
    const bool along_u = basis->IsKind(STANDARD_TYPE(Geom_SurfaceOfLinearExtrusion));  // extrusions: the curve runs along u
    const double c0 = along_u ? u0 : v0, c1 = along_u ? u1 : v1;
    GeomConvert_ApproxCurve approx(new Geom_TrimmedCurve(curve, c0, c1), tolerance, GeomAbs_C2, 200, 9);
    if (!approx.HasResult()) throw InputError("offset curve of a swept surface could not be approximated by NURBS");
    Handle(Geom_Surface) swept;
    if (auto e = Handle(Geom_SurfaceOfLinearExtrusion)::DownCast(basis))
      swept = new Geom_SurfaceOfLinearExtrusion(approx.Curve(), e->Direction());
    else
      swept = new Geom_SurfaceOfRevolution(approx.Curve(), Handle(Geom_SurfaceOfRevolution)::DownCast(basis)->Axis());
    ConvertedSurface out = surface_to_nurbs(swept, u0, u1, v0, v1, tolerance);
    out.approximated = true;
    out.deviation = std::max(measure_deviation(surface, out.nurbs, out.map, true), approx.MaxError());
    if (!std::isfinite(out.deviation)) throw InputError("swept offset curve: its approximation has no finite deviation");
    out.allowance = kAllowanceFactor * out.deviation;
    return out;
  }

  // Elementary surfaces over the range itself (their knots start at u0, v0);
  // any other through OCCT's conversion of the trimmed surface.
  Handle(Geom_BSplineSurface) b = elementary_to_bspline(basis, u0, u1, v0, v1);
  const bool elementary = !b.IsNull();
  if (!elementary) b = GeomConvert::SurfaceToBSplineSurface(source);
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
  if (!elementary && source != basis && basis->IsUPeriodic()) realign(out.nurbs.knots_u, out.nurbs.u_min(), u0, basis->UPeriod());
  if (!elementary && source != basis && basis->IsVPeriodic()) realign(out.nurbs.knots_v, out.nurbs.v_min(), v0, basis->VPeriod());
  const std::string problem = validate(out.nurbs);
  if (!problem.empty()) throw InputError("converted surface is invalid: " + problem);
  bool exact = true;
  out.map.u = fit_direction(surface, out.nurbs, true, tolerance, exact);
  out.map.v = fit_direction(surface, out.nurbs, false, tolerance, exact);
  // No law maps our parameters onto the surface's: the trims (in its parameters)
  // could not be placed on ours. Approximate in its own parameters instead.
  if (!exact) return approximate(surface, source, tolerance);
  out.deviation = measure_deviation(surface, out.nurbs, out.map);
  return out;
}

double measure_deviation(const Handle(Geom_Surface)& surface, const NurbsSurface& s, const ParamMap& map, bool dense) {
  const double a0 = s.u_min(), a1 = s.u_max(), b0 = s.v_min(), b1 = s.v_max();
  double dev = 0;
  auto probe = [&](double a, double b) {
    const Vec2 uv = map.to_original({a, b});
    const double d = gap(evaluate(s, a, b), original(surface, uv.x, uv.y));
    dev = std::isnan(d) ? INFINITY : std::max(dev, d);
  };
  // Grid lines: uniform, or kPerSpan per knot span (capped), so that every span is seen.
  auto lines = [&](const std::vector<double>& knots, int degree, int count, double lo, double hi) {
    std::vector<double> out;
    constexpr int kGrid = 12, kPerSpan = 5, kMaxLines = 200;
    if (!dense) {
      for (int i = 0; i <= kGrid; ++i) out.push_back(lo + (hi - lo) * i / kGrid);
      return out;
    }
    std::vector<double> br(knots.begin() + degree, knots.begin() + count + 1);
    br.erase(std::unique(br.begin(), br.end()), br.end());
    const int per = std::max(1, std::min(kPerSpan, kMaxLines / std::max<int>(1, int(br.size()) - 1)));
    for (size_t k = 0; k + 1 < br.size(); ++k)
      for (int i = 0; i < per; ++i) out.push_back(br[k] + (br[k + 1] - br[k]) * (i + 0.5) / per);
    for (double x : br) out.push_back(x);
    return out;
  };
  for (double a : lines(s.knots_u, s.degree_u, s.count_u, a0, a1))
    for (double b : lines(s.knots_v, s.degree_v, s.count_v, b0, b1)) probe(a, b);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ru(a0, a1), rv(b0, b1);
  for (int i = 0; i < (dense ? 2000 : 100); ++i) probe(ru(rng), rv(rng));
  return dev;
}

}  // namespace clearance::brep
