// Continua (query/bounds/continuum.h) for a query's face pairs: a lower bound that holds
// for a whole face pair (face -1: the query point), made once per pair and kept.
// Node and patch pairs whose faces' floor already settles them leave the search:
// a continuum is not subdivided.
#pragma once

#include <unordered_map>

#include "query/side.h"

namespace clearance {

// Face pair (fa, fb), faces of side a's and of side b's body (both >= 0), as one key:
// what a query keeps per face pair is keyed by it.
inline long face_pair_key(const Side& b, int fa, int fb) { return long(fa) * long(b.body()->model().faces.size()) + fb; }

class FacePairFloors {
 public:
  // size, magnitude: the scene's (continuum_floor); margin: the rounding taken off.
  FacePairFloors(const Side& a, const Side& b, double size, double magnitude, double margin);
  // Both sides have elementary faces: without them every floor is 0.
  bool any() const { return any_; }
  // The floor of face pair (fa, fb). A floor is only worth its scan over the trims
  // where it could settle or prune a pair, above `needed`; one skipped below that
  // (region_floor) is made again once `needed` drops beneath the level it was skipped at.
  double operator()(int fa, int fb, double needed);

 private:
  struct Floor {
    double value, skipped_at;  // skipped_at: -infinity once the floor is the whole one
  };
  const Side &A, &B;
  double size_, magnitude_, margin_;
  bool any_;
  std::unordered_map<long, Floor> cache_;
};

}  // namespace clearance
