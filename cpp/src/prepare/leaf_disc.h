// A leaf cell's disc: the cylinder around the centre m of its four grid points, along
// the unit normal n of its diagonals, of half-height h and radius r, that holds the
// cell's surface (its corners grown by K and the evaluation's rounding). On the line
// through two leaves' centres, each disc's shadow is thin where the cells face each
// other, as their axis-aligned boxes are not: the separating axis that parts most pairs
// of tilted cells (on wrenchnut 5052 of the traversal's 7096 leaf pairs), tested before
// a pair becomes patches.
#pragma once

#include <vector>

#include "clearance/vec.h"
#include "compute/body_tables.h"

namespace clearance {

struct CellDisc {
  double m[3];  // body frame
  float n[3];   // unit to float rounding: unit_normal() is the direction h and r hold for
  float h, r;   // rounded up
};

class Body;

// One per cell of the body, from its grid points and K (an outside cell's is left zero:
// it has no leaf).
std::vector<CellDisc> cell_discs(const Body& b);

// The disc of a leaf in the world: its centre placed, its normal in the body frame, and
// the placement (nullptr: the identity, a query point's).
struct PlacedDisc {
  Vec3 centre, n;
  double h = 0, r = 0;
  const compute::Motion* frame = nullptr;
};

// The disc's normal in double, the same at preparation and in every query.
Vec3 unit_normal(const CellDisc& d);

// A lower bound of the distance between what two discs hold, before the query's rounding
// margin: their centres' distance less each one's half-width along that line; -inf where
// not known (a NaN or infinite disc).
double disc_gap(const PlacedDisc& a, const PlacedDisc& b);

}  // namespace clearance
