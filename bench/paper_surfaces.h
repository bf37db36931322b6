// The paper's test surfaces (sec. 6, Fig. 1(a), Fig. 13): a wavy B-spline
// surface of 199x33 control points above one of 100x105, the second also
// trimmed (an outer wavy boundary and two holes), and the relative positions
// the benchmark places them in.
#pragma once

#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>
#include <vector>

namespace clearance::bench {

TopoDS_Shape upper_surface();              // 199 x 33 control points, degree 3
TopoDS_Shape lower_surface(bool trimmed);  // 100 x 105 control points, degree 3

// Four fixed positions of the upper surface (Table 1 / Table 3).
std::vector<gp_Trsf> table_positions();
// n positions along a translate-and-rotate path (Fig. 16).
std::vector<gp_Trsf> sweep_positions(int n);

}  // namespace clearance::bench
