// Parts fitted together along a continuum of closest points (a pin in its hole, a
// ball in its socket, a plate on a plate, a cone in a cone, a tube in a tube), each
// with the distance all along: the continuum tests and the query benchmark's fits.
#pragma once

#include <TopoDS_Shape.hxx>

#include <vector>

namespace clearance::test {

struct Fit {
  const char* name;
  TopoDS_Shape outer, inner;
  double gap;
};

std::vector<Fit> fits();

}  // namespace clearance::test
