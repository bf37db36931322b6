// A shape with its prepared body: what a query needs for its distance, its
// witnesses' check and its class. The OCCT shape stays beside the NURBS model,
// since the classification and the check of the witnesses ask the original.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <memory>
#include <string>
#include <vector>

#include "clearance/body.h"

namespace clearance::brep {

struct PreparedShape {
  TopoDS_Shape shape;             // as read, without the body's placement
  std::shared_ptr<Body> body;
  std::vector<std::string> warnings;  // what the result cannot vouch for: faces left out, approximations, an invalid shape
  // The shape's elements in TopExp::MapShapes order: FaceN is faces(N).
  TopTools_IndexedMapOfShape faces, edges, vertices;
};

// Converts and prepares a shape (brep/model_from_shape.h, then prepare()), and says
// what the result cannot vouch for: elements left out, faces approximated, a shape
// failing OCCT's validity check (BRepCheck).
std::shared_ptr<PreparedShape> prepare_shape(const TopoDS_Shape& shape, const PrepareOptions& options);

// The placed OCCT shape (the body's placement applied).
TopoDS_Shape placed_shape(const PreparedShape& p);

}  // namespace clearance::brep
