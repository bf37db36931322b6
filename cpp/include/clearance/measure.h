// A query on shapes, start to end (the OCCT side of the public API): a shape and its
// prepared body (PreparedShape), measured against another or against a point. The
// certified distance of the models (clearance/distance.h), the witnesses moved onto
// the original shapes and checked there (brep/witness_check.h), and the pair's class
// (brep/classify.h), with everything the result cannot vouch for in `warnings`.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "clearance/body.h"
#include "clearance/distance.h"
#include "clearance/membership.h"
#include "clearance/verdict.h"

namespace clearance {

namespace brep {

struct PreparedShape {
  TopoDS_Shape shape;                 // as read, without the body's placement
  std::shared_ptr<Body> body;
  std::vector<std::string> warnings;  // what the result cannot vouch for: faces left out, approximations, an invalid shape
  // The shape's elements in TopExp::MapShapes order: FaceN is faces(N).
  TopTools_IndexedMapOfShape faces, edges, vertices;
  // Each face's parameter box (BRepTools::UVBounds; faces(N) at N - 1), once: the witness
  // check's classifier tolerance is a hair of it, and computing it per query was a sixth
  // of a CrankArm call.
  std::vector<std::array<double, 4>> uv_bounds;
  // Its solids, and whether every face bounds one of them (no loose face, shell, wire or
  // vertex beside): then the faces close around the solids' inside, which the core's
  // membership test (clearance/membership.h) needs.
  bool has_solid = false, faces_bound_solids = false;
};

// Converts and prepares a shape (model_from_shape, then prepare()), and says what
// the result cannot vouch for: elements left out, faces approximated, a shape
// failing OCCT's validity check (BRepCheck).
std::shared_ptr<PreparedShape> prepare_shape(const TopoDS_Shape& shape, const PrepareOptions& options);

struct Classification {
  ContactStatus status = ContactStatus::clear;
  double overlap_volume = -1;  // when asked and both are solids; -1 otherwise
  std::string overlap_problem;  // asked for, and the Boolean failed or ran past its time (brep/overlap.h)
  // Who decided: the core from the certified model (clearance/membership.h), or OCCT
  // (BRepClass3d and Boolean common) where the core had no proof.
  bool by_core = false;
  // Interference proven by the core: a point inside both, at least `depth` from both
  // boundaries (certified); depth < 0 otherwise.
  Vec3 inner_point;
  double depth = -1;
};

struct WitnessCheck {
  double offset[2] = {0, 0};  // how far each witness lay from its element (0 for a query point)
};

// What a result cannot vouch for, and which input it is about.
struct Warning {
  enum class About { pair, first, second } about = About::pair;  // pair: both, or a point query's one shape
  std::string text;
};

struct Measurement {
  DistanceResult distance;
  Classification classification;
  WitnessCheck check;
  std::vector<Warning> warnings;
  // The shapes' own tolerance at the witnesses (OCCT's, BRep_Tool::Tolerance of the
  // vertex, edge or face each lies on; the larger of the two): how far the shape's
  // edges may lie from its faces there. The certificate is of the faces as given; a
  // requested tolerance below this is finer than the model itself (a warning says so).
  double model_tolerance = 0;
  // Interfering solids, when asked for: how far a must move to come free of b
  // (translation_depth in clearance/membership.h); depth.interferes false otherwise.
  Depth depth;
};

// `depth_direction`: non-null asks for the translation depth of interfering solids along it
// (a zero vector: along the axis their boxes part soonest).
Measurement measure(const PreparedShape& a, const PreparedShape& b, const DistanceRequest& request, bool want_volume,
                    const Vec3* depth_direction = nullptr);
Measurement measure(const Vec3& point, const PreparedShape& b, const DistanceRequest& request);

}  // namespace brep
}  // namespace clearance
