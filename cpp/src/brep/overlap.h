// The common volume of two solids, on request (never for a verdict: the core decides
// those, clearance/membership.h): OCCT's Boolean common with a fuzzy value, stopped
// at a time limit.
#pragma once

#include <TopoDS_Shape.hxx>

#include <string>

namespace clearance::brep {

struct Overlap {
  double volume = -1;   // -1 when the Boolean gave none
  std::string problem;  // why not: "the Boolean failed", "the Boolean ran past its 30 s"; empty when it succeeded
  TopoDS_Shape common;  // the common solid itself (null without one): for pictures
};

// `fuzzy`: OCCT's fuzzy value (faces that close count as one), `seconds`: the Boolean is
// stopped once it runs longer (its progress indicator's UserBreak).
Overlap common_volume(const TopoDS_Shape& a, const TopoDS_Shape& b, double fuzzy, double seconds);

}  // namespace clearance::brep
