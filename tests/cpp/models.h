// Test models: generated shapes covering every surface type the adapter
// converts, the bundled files in tests/data, and ../shared/models when present.
#pragma once

#include <TopoDS_Shape.hxx>
#include <random>
#include <string>
#include <vector>

#include "clearance/nurbs.h"

namespace clearance::test {

struct NamedShape {
  std::string name;
  TopoDS_Shape shape;
};

std::vector<NamedShape> generated_shapes();
// A compound of edges no face uses, one of every curve type (line, circle, arc,
// ellipse, hyperbola, parabola, B-spline, Bezier, offset), and one loose vertex.
TopoDS_Shape free_elements_shape();
std::vector<std::string> bundled_model_files();   // tests/data
// The shape written to a STEP file (a temporary one, `name` in its name) and read
// back with brep::read_shape_file, as a STEP export from FreeCAD comes back.
TopoDS_Shape step_round_trip(const TopoDS_Shape& shape, const std::string& name);
std::vector<std::string> shared_model_files();    // ../shared/models, empty when absent

// A random clamped NURBS surface: degrees 1..max_degree, random interior knot
// multiplicities, weights in [0.1, 10] when rational.
NurbsSurface random_surface(std::mt19937& rng, int max_degree, bool rational);

// One bicubic rational span with weights 0.05 .. 20 (issue 30): one corner's parametric
// curvature is a thousand times the rest's.
NurbsSurface uneven_weights_surface();

}  // namespace clearance::test
