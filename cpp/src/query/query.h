// What the stages of one distance query share (query/distance.cpp), in three parts
// with one owner each (docs/ARCHITECTURE.md, "A query"):
//  - QueryContext: what was asked and what follows from it, fixed when the query
//    starts (the sides, the request, the scene's scale and rounding margin, the
//    tolerance and the aim, the decision's threshold, the caps, the backends);
//  - the incumbent upper bound with its witnesses (UpperBound), which only its own
//    offers lower;
//  - the statistics the stages add to.
// Each stage returns what it proved (a floor and why it stopped); finalize() in
// query/distance.cpp alone turns that into the result's interval, stop reason and
// decision.
#pragma once

#include <chrono>
#include <memory>

#include "clearance/distance.h"
#include "compute/backend.h"
#include "query/bounds/face_pair_floors.h"
#include "query/side.h"
#include "query/witness/upper_bound.h"

namespace clearance {

class QueryContext {
 public:
  using Clock = std::chrono::steady_clock;

  QueryContext(const Side& a, const Side& b, const DistanceRequest& request);

  const Side &A, &B;
  const DistanceRequest& req;
  const Clock::time_point start = Clock::now();
  const std::shared_ptr<compute::Backend> backend;  // the bodies' device
  const std::shared_ptr<compute::Backend> host;     // small levels (device_min_pairs)

  const double size;       // the scene's diagonal
  const double magnitude;  // its largest coordinate
  // Rounding of the double geometry behind each lower bound: relative to the scene's
  // size and to its coordinates' magnitude.
  const double margin;
  // Approximated faces: the model's lower bound drops by both sides' allowances, and the
  // witnesses, moved onto the shapes (brep/witness_check.h), may add as much to `upper`.
  const double allowance;
  const double tolerance;  // absolute: the request's, or its relative tolerance times `size`
  // The refinement aims that much tighter than the tolerance (down to a tenth of it;
  // beyond that the tolerance cannot be met, and the result says so).
  const double target;
  // A decision at X (minimum_clearance), made to within the tolerance: the pair passes
  // once its lower bound reaches X - tolerance (a fit at its specification is not failed
  // on the tolerance's last micrometre) and fails once its upper bound falls below
  // that. (At a minimum of 0, or near it: a positive distance passes once the lower
  // bound is twice the tolerance, clear of what the classification calls touching;
  // touching is the classification's to judge.) X < 0: no decision asked for.
  const double X;
  const bool deciding;
  // Pairs whose lower bound reaches this cannot change the decision, and are dropped
  // like those above `upper`.
  const double decide_at;
  const long refinement_cap, traversal_cap;  // pairs held at once (max_pairs, memory_budget)

  // The decision, the one rule: passes once the certified lower bound (the model's,
  // less the allowance) reaches X; fails once the model's upper bound, plus what moving
  // the witnesses onto the shapes may add, is below X.
  Decision decide(double certified_lower, double model_upper) const;
  bool out_of_time() const;
  // The time limit or the caller's cancellation, or none.
  StopReason interrupted() const;
  // The backend for a batch of this many pairs (a traversal level, a refinement round).
  compute::Backend& backend_for(size_t pairs) const;
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

// What a stage proved: a lower bound of everything it settled or gave up (INFINITY:
// nothing), and why it stopped (none: it ran to its end).
struct StageProof {
  double floor = INFINITY;
  StopReason stop = StopReason::none;
};

// A stage's own time: the witness searches it runs are the polish stage's (t_polish).
class StageTimer {
 public:
  explicit StageTimer(const DistanceStats& stats) : stats_(stats), polish_before_(stats.t_polish) {}
  double seconds() const {
    return std::chrono::duration<double>(QueryContext::Clock::now() - start_).count() - (stats_.t_polish - polish_before_);
  }

 private:
  const DistanceStats& stats_;
  const QueryContext::Clock::time_point start_ = QueryContext::Clock::now();
  const double polish_before_;
};

struct Query {
  Query(const Side& a, const Side& b, const DistanceRequest& request);

  const QueryContext ctx;
  DistanceStats stats;    // counters and times, added to by every stage
  UpperBound best;        // the incumbent: the nearest pair of real points, with their witnesses
  FacePairFloors floors;  // the continua's floors, made once per face pair and kept

  // Pairs above this cannot matter.
  double cutoff() const { return std::min(best.d(), ctx.decide_at); }
  // Face pairs whose continuum floor is below this cannot settle anything: what the
  // floors are asked to reach (FacePairFloors' `needed`).
  double floor_needed() const { return cutoff() - ctx.target + ctx.margin; }
  // Whether a stage with this (model) lower bound has decided the question asked.
  bool decided(double low) const { return ctx.decide(low - ctx.allowance, best.d()) != Decision::none; }
};

}  // namespace clearance
