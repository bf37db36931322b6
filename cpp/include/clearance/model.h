// The Model: a B-rep reduced to plain data the compute layer can use without
// OCCT: every face an exact NURBS surface in double precision with its trims as
// UV polylines, and the ids FreeCAD shows (FaceN, EdgeN).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "clearance/nurbs.h"
#include "clearance/param_map.h"

namespace clearance {

// A closed loop in the face's NURBS parameter space (our (s, t), not the
// original face's (u, v)), built from the pcurves of one wire.
struct TrimLoop {
  std::vector<Vec2> points;  // closed: the last point joins the first
  std::vector<uint8_t> exact;  // per segment (i, i+1 mod n): 1 where it lies on the exact pcurve (a straight pcurve)
  bool outer = false;        // the face's outer wire (others are holes)
  double deviation = 0.0;    // max distance polyline <-> exact pcurve, in (s, t): a proven bound (brep/chord_bound.h)
  // Per segment (i, i+1 mod n): its own bound, at most `deviation` (a trim's gentle
  // stretches lie far closer to their chords than its tightest bend); empty: `deviation`.
  std::vector<double> deviations;
  bool proven = true;        // false where a pcurve's deviation is only measured on probes (an offset pcurve)
  // Segments on a circle in (s, t) (a hole drilled in a plane): arc[i] >= 0 indexes
  // `circles` for segment i, whose exact curve is that circle's short arc between the
  // segment's ends; -1 otherwise. Empty when no segment is. A circle is (s, t, radius).
  std::vector<int> arc;
  std::vector<Vec3> circles;
  // Per circle: how far its exact pcurve may lie from it (0 for OCCT's own circles; a
  // proven bound for a rational B-spline recognized as one).
  std::vector<double> circle_deviations;
};

// One use of an edge by a face: the edge as a curve on the face.
struct EdgeUse {
  int edge_id = 0;              // 1-based index in TopExp::MapShapes(shape, EDGE): "EdgeN"
  bool seam = false;            // a seam edge is used twice by its face
  bool degenerate = false;      // collapses to a point in 3D (sphere pole, cone apex)
  std::vector<double> t;        // edge parameter at each sample, as Edge.valueAt(t) takes it
  std::vector<Vec2> st;         // the pcurve at those parameters, in our (s, t)
  double deviation = 0.0;       // max measured distance polyline <-> exact pcurve, in (s, t)
  std::vector<double> deviations;  // per segment (st[k], st[k + 1]): its own proven bound, at most `deviation`
  int vertex_first = 0, vertex_last = 0;  // "VertexN" at t.front() and at t.back() (TopExp::MapShapes order); 0: none
};

// The elementary surface a face lies on, in the model's frame, when it is one:
// where two faces' distance is constant along them (parallel planes, coaxial
// cylinders, concentric spheres, coaxial tori of one major radius, coaxial cones
// of one angle opening the same way: a pin in its hole, a ball in its socket) the
// query bounds the whole continuum at once (query/bounds/continuum.h) instead of
// subdividing it cell by cell.
struct Analytic {
  enum class Kind { none, plane, cylinder, sphere, cone, torus };
  Kind kind = Kind::none;
  Vec3 origin;         // plane: a point of it; cylinder: of its axis; sphere, torus: the centre; cone: the apex
  Vec3 axis;           // unit: the plane's normal, the axis of a cylinder, cone or torus
  double radius = 0;   // cylinder, sphere; torus: the major radius
  double minor = 0;    // torus: the minor radius
  double angle = 0;    // cone: its half angle, in (0, pi/2)
  int nappe = 0;       // cone: +1 when the face lies where (q - apex) . axis > 0, -1 where < 0
  // How far the face's NURBS may lie from this surface: 0 for OCCT's own forms (exact to
  // the conversion's rounding); a proven bound for a form recognized in the NURBS.
  double deviation = 0;
};

// A face of the shape, or an edge or vertex that no face uses, which stands
// here as a surface constant along t (brep/free_elements.h).
struct Face {
  int id = 0;                   // 1-based index in TopExp::MapShapes(shape, FACE): "FaceN"; 0 for a free edge or vertex
  int free_edge = 0;            // "EdgeN" when this stands for that edge: S(s, t) = C(s), no loops, edges[0] is the edge
  int free_vertex = 0;          // "VertexN" when this stands for that vertex: S(s, t) = P
  std::string surface_type;     // the original surface: Plane, Cylinder, BSpline, ...
  NurbsSurface surface;         // exact NURBS over our parameters (s, t)
  ParamMap param_map;           // our (s, t) <-> the original face's (u, v)
  std::vector<TrimLoop> loops;  // outer loop first, then holes
  std::vector<EdgeUse> edges;
  bool reversed = false;        // face orientation is opposite to the surface normal
  double conversion_deviation = 0.0;  // max measured |NURBS(s,t) - original(u(s), v(t))|
  // The surface (or edge curve) has no exact NURBS form, or no law maps our
  // parameters onto its own: `surface` approximates it. Every distance bound of
  // this face is widened by `allowance`, which bounds the distance between the
  // two (measured on dense samples, with a safety factor); witnesses on it are
  // moved onto the original before they are returned.
  bool approximated = false;
  double allowance = 0.0;
  Analytic analytic;            // the elementary surface it lies on exactly, if any
  // Where `analytic` is none: a cylinder recognized in the NURBS itself (a STEP file's
  // rational B-spline hole, model/surface_fit.h), within its `deviation`. Only bounds
  // that carry that deviation read it (the shell separator's contact proof).
  Analytic fit;
};

// The name FreeCAD shows for what a Face stands for: "FaceN", "EdgeN" or "VertexN".
inline std::string element_name(const Face& f) {
  return f.free_edge ? "Edge" + std::to_string(f.free_edge)
         : f.free_vertex ? "Vertex" + std::to_string(f.free_vertex) : "Face" + std::to_string(f.id);
}

// A face (or free edge) the adapter could not convert: reported, never silently
// dropped. Its box (the model's frame, OCCT's bounding box with the element's
// tolerance) still bounds the distance from below: the query takes it into account.
struct ElementIssue {
  std::string element;  // "FaceN", "EdgeN"
  std::string reason;
  Vec3 lo{-INFINITY, -INFINITY, -INFINITY}, hi{INFINITY, INFINITY, INFINITY};  // infinite when unknown
};

struct Model {
  std::vector<Face> faces;
  std::vector<ElementIssue> failed;
  int face_count = 0;           // faces in the input shape (converted + failed), free edges and vertices not counted
  int edge_count = 0;
  double size = 0.0;            // diagonal of the shape's bounding box: the scale for relative tolerances
};

}  // namespace clearance
