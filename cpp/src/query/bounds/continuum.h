// Continua of minima certified as a whole: a pin in its hole has a circle (or a
// band) of closest points, and subdividing the pair cell by cell closes the gap
// only linearly. For two faces on elementary surfaces related so that a
// 1-Lipschitz function is constant on each (the distance to the common centre on
// concentric spheres, to the common core circle on coaxial tori, the height along
// the common normal on parallel planes, the offset across parallel coaxial cones),
// any point of one is at least the difference of those constants from any point of
// the other: a lower bound for every patch pair of the two faces at once. Cylinders
// and cones on parallel axes: axial_floor, below.
#pragma once

#include "clearance/model.h"
#include "compute/body_tables.h"
#include "compute/kernel_types.h"
#include "prepare/body.h"

namespace clearance {

// The bound for faces on surfaces a and b (model frames) placed by ma and mb; 0
// when no such relation holds. `scale` is the scene's size and `magnitude` its
// largest coordinate: the relation is accepted up to rounding (1e-9 of the
// scale), and its effect over the scene is taken off the bound.
double continuum_floor(const Analytic& a, const compute::Motion& ma, const Analytic& b, const compute::Motion& mb,
                       double scale, double magnitude);

// For a face on a sphere (a, centre c, radius r) and one on any elementary surface b:
// a point of b's face lies at least b's point floor at c from c (its distance to the
// whole surface), so at least that less r from any point of the sphere. Exact where
// b's point nearest c lies on its face and the sphere's face holds the point towards
// it (a ball in a socket's fillet, a ball end over a shaft). 0 where b reaches within
// r of c, or a is no sphere.
double sphere_floor(const Analytic& a, const compute::Motion& ma, const Analytic& b, const compute::Motion& mb);

// For faces x and y on cylinders, cones or tori whose axes are parallel, coaxial or e
// apart (a pin off centre in its bore, the bore's chamfer, a shaft in a ring's fillet):
// the distance to y's axis is 1-Lipschitz; over y it spans y's radii, over x at most e
// more or less than x's (a cone's from its face's heights above the apex, a torus' its
// tube's). The gap between those ranges bounds the pair from below. 0 for other kinds,
// or axes not parallel.
double axial_floor(const Face& x, const compute::Motion& mx, const Face& y, const compute::Motion& my, double scale,
                   double magnitude);

// A face's net box (prepare/body.h) placed by m: the box of its eight corners moved
// (under a rotation a box of the box, looser, still holding the surface).
NetBox placed_net(const NetBox& local, const compute::Motion& m);

// Any two faces by their placed nets' boxes (placed_net), less their approximations'
// allowances and conversions' deviations: the gap a hole's wall keeps from a plate
// beneath it (AS1's l-bracket lifted 7 above its plate), which cell by cell closes
// only linearly along the rims of both.
double net_floor(const Face& x, const NetBox& net_x, const Face& y, const NetBox& net_y);

// Surface a placed by m, for the kernels (kernels/shared/patch_bound.h), which compute
// the point and triangle floors below.
compute::SurfaceRecord surface_record(const Analytic& a, const compute::Motion& m);

// For a point: its distance to the whole surface a (placed by ma), a lower bound of
// its distance to any face on it (a point at a sphere's centre, on a cylinder's axis).
double point_floor(const Analytic& a, const compute::Motion& ma, const Vec3& p);

// For a triangle (three placed points, a degenerate one for a segment or a point):
// a lower bound of the distance from its points to the whole surface a (placed by
// ma), from the range of the surface's 1-Lipschitz distance function over it (the
// distance to a cylinder's axis, to a sphere's centre, the height above a plane);
// 0 for other kinds. A patch within K of its triangles is that bound less K away.
double triangle_floor(const Analytic& a, const compute::Motion& ma, const Vec3 tri[3]);

// The point of the whole surface a (placed by ma) nearest to q: the foot on a plane,
// straight out from a cylinder's axis, a sphere's centre or a torus' core circle, on a
// cone's generator in q's half-plane (its face's nappe); false where q is on the axis
// or centre, or nearest a cone's apex (no single nearest point).
// On a continuum, the point across from a point of one face is a closest point.
bool nearest_on_surface(const Analytic& a, const compute::Motion& ma, const Vec3& q, Vec3& out);

// For a planar face with its trims (an affine NURBS plane: degree 1, 2 x 2 poles)
// against a whole sphere, or a cylinder or cone whose axis is normal to the plane (a
// pin through a plate's hole, a cone's end disk in a conical hole): the distance to
// the sphere's centre, to the axis, or the offset across the cone's generators, is
// 1-Lipschitz and its range over the trimmed region follows from the trim polygon
// (grown by its proven deviation): the region's least and greatest distance to
// the centre's foot. Its distance to the surface's value (the radius) bounds the
// face pair from below: the hole's rim settles at R - r, not cell by cell. 0 for
// other kinds.
// A caller that only uses a floor above `needed` saves the scan over the trims (a
// plate's face carries hundreds of segments): where a few of the region's own
// points already lie within `needed` of the surface, the floor cannot exceed it, and
// 0 comes back with *skipped set.
double region_floor(const Face& plane, const compute::Motion& mp, const Analytic& other, const compute::Motion& mo,
                    double scale, double magnitude, double needed = -INFINITY, bool* skipped = nullptr);

// The same scan for a planar face whose normal is the unit `axis` (world frame): the
// range [lo, hi] of the distance to the line through `origin` along it, over the
// face's trimmed region, placed by mf. False where region_floor would not apply.
bool region_rho_range(const Face& plane, const compute::Motion& mf, const Vec3& origin, const Vec3& axis, double scale,
                      double magnitude, double& lo, double& hi);

}  // namespace clearance
