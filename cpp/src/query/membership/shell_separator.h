// Contact of a pin in its hole, proven from the certified model (docs/ARCHITECTURE.md,
// "Classification in the core"): the plane separator's analogue for surfaces that
// touch along a cylinder, where no plane keeps the two solids apart.
#pragma once

#include "prepare/body.h"

namespace clearance {

// True where no point lies deeper than `tol` inside both solids a and b (every face of
// each bounds a solid; the caller knows). The separator is the cylinder of a pin face
// of one and a coaxial hole face of the other, radius R about axis z, alone or with a
// plane z = c normal to it (a bolt's head resting on the plate its shank goes through):
// g = rho - R, or g = min(rho - R, f) with f the height below the plane on the holed
// side, or g = max(rho - R, f) (a pin at the bottom of a blind hole). Within a region W (a tube rho < Rmax about the axis, or a tube cut by a slab
// in z) that holds one of the two solids whole, every face of the pin's solid I that
// meets W has g <= eI, and every face of the holed one O has g >= -eO (per face, from
// its cylinder's proven deviation, a planar face's trims, or its control net's hull).
// Then no point of I in W has g > eI: that region, within W, is connected and reaches
// a point outside I (unbounded, or a point the check proves outside), and I's
// boundary never enters it. Likewise O in W keeps g >= -eO. A ball inside both lies in
// W (it lies in the solid W holds), so in the band -eO <= g <= eI, which g crosses at
// rate 1 along rho (at 1/sqrt(2) along rho and down the plane together, both terms
// rising, so their min and their max):
// its radius is at most (eI + eO) / 2, or (eI + eO) / sqrt(2) (a ball just above `tol`
// whose centre lies nearer the axis than that, where rho turns back, still reaches
// g < -eO: at the axis for the min, down the plane for the max, R being above 2 tol
// + eO). Where that is at most `tol` the pair is in contact. False where no candidate proves it (the caller goes on
// to its other proofs, or to undetermined). `membership_tests` counts the point tests
// a slab's region took.
bool separated_by_shell(const Body& a, const Body& b, double tol, int& membership_tests);

}  // namespace clearance
