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
};

// The surface's kind as FreeCAD users know it: Plane, Cylinder, Cone, Sphere,
// Torus, Revolution, Extrusion, Offset, Bezier, BSpline (trimmed surfaces unwrapped).
std::string surface_type_name(const Handle(Geom_Surface)& surface);

// `tolerance` is the distance under which the map counts as exact (the model's
// size times a small factor). Throws InputError or Standard_Failure on failure.
ConvertedSurface surface_to_nurbs(const Handle(Geom_Surface)& surface, double u0, double u1,
                                  double v0, double v1, double tolerance);

// Max |nurbs(s,t) - original(map(s,t))| over a grid and seeded random samples.
double measure_deviation(const Handle(Geom_Surface)& surface, const NurbsSurface& nurbs,
                         const ParamMap& map);

}  // namespace clearance::brep
