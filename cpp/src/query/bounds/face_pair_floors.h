// Continua (query/bounds/continuum.h) for a query's face pairs: a lower bound that holds
// for a whole face pair (face -1: the query point), made once per pair and kept.
// Node and patch pairs whose faces' floor already settles them leave the search:
// a continuum is not subdivided.
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "query/bounds/continuum.h"
#include "query/side.h"

namespace clearance {

// Face pair (fa, fb), faces of side a's and of side b's body (both >= 0), as one key:
// what a query keeps per face pair is keyed by it.
inline long face_pair_key(const Side& b, int fa, int fb) { return long(fa) * long(b.body()->model().faces.size()) + fb; }

class FacePairFloors {
 public:
  // size, magnitude: the scene's (continuum_floor); margin: the rounding taken off.
  FacePairFloors(const Side& a, const Side& b, double size, double magnitude, double margin);
  // Some floor can be positive: both sides have elementary faces (continua, region
  // floors), or both are bodies (their faces' control nets' boxes, net_floor).
  bool any() const { return any_; }
  // Both sides have elementary faces: the kernels' patch floors against them count.
  bool surfaces() const { return surfaces_; }
  // The floor of face pair (fa, fb). A floor is only worth its scan over the trims
  // where it could settle or prune a pair, above `needed`; one skipped below that
  // (region_floor) is made again once `needed` drops beneath the level it was skipped at.
  double operator()(int fa, int fb, double needed);
  // Whether that floor (asked for before) came from the faces' elementary surfaces:
  // a continuum, whose witnesses lie across from each other (continuum_witness).
  bool elementary(int fa, int fb) const;
  // The largest floor made so far.
  double top() const { return top_; }

 private:
  struct Floor {
    double value, skipped_at;  // skipped_at: -infinity once the floor is the whole one
    bool elementary;           // the surfaces' relation gave it, not the control nets' boxes
  };
  // Face f's net box on side s (Body::nets), placed once per query.
  const NetBox& net(const Side& s, std::vector<std::optional<NetBox>>& placed, int f);

  const Side &A, &B;
  double size_, magnitude_, margin_;
  bool surfaces_, any_;
  std::unordered_map<long, Floor> cache_;
  // The last pair asked for: a traversal level asks for one face pair many times running.
  int last_a_ = -1, last_b_ = -1;
  Floor last_{0, INFINITY, false};
  double top_ = 0;
  std::vector<std::optional<NetBox>> nets_a_, nets_b_;
};

}  // namespace clearance
