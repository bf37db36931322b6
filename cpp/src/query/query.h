// What the stages of one distance query share (query/distance.cpp): the two sides,
// the tolerance and the decision asked for, the caps, the clock, the upper bound
// with its witnesses, the continua's floors and the result's counters.
#pragma once

#include <chrono>
#include <memory>

#include "clearance/distance.h"
#include "compute/backend.h"
#include "query/face_pair_floors.h"
#include "query/side.h"
#include "query/upper_bound.h"

namespace clearance {

struct Query {
  using Clock = std::chrono::steady_clock;

  Query(const Side& a, const Side& b, const DistanceRequest& request);

  const Side &A, &B;
  const DistanceRequest& req;
  const Clock::time_point start = Clock::now();
  DistanceResult res;                         // filled in by the stages
  std::shared_ptr<compute::Backend> backend;  // the bodies' device, kept alive if a fallback swaps it
  std::shared_ptr<compute::Backend> host;     // small levels (device_min_pairs)

  double size;       // the scene's diagonal
  double magnitude;  // its largest coordinate
  // Rounding of the double geometry behind each lower bound: relative to the scene's
  // size and to its coordinates' magnitude.
  double margin;
  // Approximated faces: the model's lower bound drops by both sides' allowances, and the
  // witnesses, moved onto the shapes (brep/witness_check.h), may add as much to `upper`.
  double allowance;
  // The refinement aims that much tighter than the tolerance (down to a tenth of it;
  // beyond that the tolerance cannot be met, and the result says so).
  double target;
  // A decision at X (minimum_clearance), made to within the tolerance: the pair passes
  // once its lower bound reaches X - tolerance (a fit at its specification is not failed
  // on the tolerance's last micrometre) and fails once its upper bound falls below
  // that. (At a minimum of 0, or near it: a positive distance passes once the lower
  // bound is twice the tolerance, clear of what the classification calls touching;
  // touching is the classification's to judge.) X < 0: no decision asked for.
  double X;
  bool deciding;
  // Pairs whose lower bound reaches this cannot change the decision, and are dropped
  // like those above `upper`.
  double decide_at;
  long refinement_cap, traversal_cap;  // pairs held at once (max_pairs, memory_budget)

  UpperBound best;
  FacePairFloors floors;

  // Pairs above this cannot matter.
  double cutoff() const { return std::min(best.d, decide_at); }
  // With a decision asked for: +1 passes at lower bound `low`, -1 fails, 0 not yet.
  int decided(double low) const;
  bool out_of_time() const;
  // The time limit or the caller's cancellation, or none.
  StopReason interrupted() const;
  // The backend for a batch of this many pairs (a traversal level, a refinement round).
  compute::Backend& backend_for(size_t pairs) const;
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

}  // namespace clearance
