// One face's surface, over the face's UV bounds, as an exact NURBS surface plus
// the map from its parameters to the original ones (clearance/param_map.h).
#pragma once

#include <Geom_Surface.hxx>
#include <string>

#include "clearance/nurbs.h"
#include "clearance/param_map.h"

namespace clearance::brep {

struct ConvertedSurface {
  NurbsSurface nurbs;
  ParamMap map;
  double deviation = 0.0;  // max measured |nurbs(s,t) - original(map(s,t))|
  // The surface has no exact NURBS form, or no parameter law reproduces it: it was
  // approximated in its own parametrization (the map is the identity) and
  // `allowance` bounds |nurbs(u,v) - original(u,v)| (measured: kAllowanceFactor times
  // the largest deviation found on dense samples and by OCCT's approximation).
  bool approximated = false;
  double allowance = 0.0;
};

// Safety factor on a measured approximation deviation: dense samples see the
// error function between its peaks, which a smooth error passes by little.
constexpr double kAllowanceFactor = 2.0;

// The surface's kind as FreeCAD users know it: Plane, Cylinder, Cone, Sphere,
// Torus, Revolution, Extrusion, Offset, Bezier, BSpline (trimmed surfaces unwrapped).
std::string surface_type_name(const Handle(Geom_Surface)& surface);

// `tolerance` is the distance under which the map counts as exact (the model's
// size times a small factor), and the target of an approximation. Throws
// InputError or Standard_Failure on failure.
ConvertedSurface surface_to_nurbs(const Handle(Geom_Surface)& surface, double u0, double u1,
                                  double v0, double v1, double tolerance);

// Max |nurbs(s,t) - original(map(s,t))| over a grid and seeded random samples;
// `dense`: a grid of several samples per knot span of the NURBS (up to ~40k).
double measure_deviation(const Handle(Geom_Surface)& surface, const NurbsSurface& nurbs,
                         const ParamMap& map, bool dense = false);

}  // namespace clearance::brep
