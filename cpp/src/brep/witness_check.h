// Every witness is checked on the original OCCT shape before it is returned:
// a witness on a face must lie on that face of the shape, one on a free edge on
// that edge, one at a free vertex at it. Two reasons make a witness of the model
// lie off the shape: its face is approximated (Face::approximated; the witness is
// then within the face's allowance of it), or it sits inside a trim polyline but
// just outside the curved trim itself (within the polyline's deviation). Either
// way it is moved onto the element's nearest point, and `upper` becomes the
// distance of the moved witnesses: a distance between two points of the shapes,
// as the certificate needs. How far each one moved is kept: anything beyond those
// two reasons is a bug, and the tests look.
#pragma once

#include "clearance/measure.h"

namespace clearance::brep {

// `a` null: a point query (r.w1 is the point). Moves r.w1 and r.w2 onto their
// elements, then sets r.upper and r.tolerance_reached from them.
WitnessCheck check_witnesses(const PreparedShape* a, const PreparedShape& b, DistanceResult& r);

}  // namespace clearance::brep
