// The upper bound of a query (paper sec. 3.1): the nearest pair of real surface
// points inside the trims found so far, with their witnesses, offered by every
// stage (grid points under node pairs, patch corners, the continua's points), and
// the witness search that lowers it (Newton on both faces, query/witness/newton.h).
// `upper` is always the distance of the two witnesses.
#pragma once

#include <utility>
#include <vector>

#include "clearance/distance.h"
#include "compute/backend.h"
#include "query/witness/newton.h"
#include "query/side.h"

namespace clearance {

class UpperBound {
 public:
  UpperBound(const Side& a, const Side& b, DistanceStats& stats) : A(a), B(b), stats_(stats) {}

  double d() const { return d_; }  // the upper bound: |a().point - b().point|
  const Witness& a() const { return a_; }
  const Witness& b() const { return b_; }

  // The one way the incumbent changes: a pair of real points nearer than it.
  void offer(double dist, const Witness& wa, const Witness& wb) {
    if (dist < d_) { d_ = dist; a_ = wa; b_ = wb; }
  }
  // The real points under node pairs (pairs[2i], pairs[2i+1]): a few flops each, and a
  // good upper bound early is what lets the boxes prune. With box distances `mm`, pairs
  // that cannot beat the best are skipped.
  void offer_reps(const std::vector<int>& pairs, const std::vector<compute::MinMax>* mm);
  // Boxes that touch within `within` (mm): likely contact or interference. Newton from the
  // real points of the touching pair whose points are nearest: where many boxes touch (a
  // part moved into its copy), the first of them is as likely as not to lead Newton to a
  // distant local minimum.
  void polish_touching(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, double within);
  // Newton from (qa, qb), both kept on their faces; offered when both end there.
  void polish_from(PolishPoint qa, PolishPoint qb);
  // Newton from the real points under node pair (na, nb).
  void polish_nodes(int na, int nb);
  // Newton from the current witnesses.
  void polish_best();
  // A polish from these points within these regions would, as a rule, end where an
  // earlier one ended (Newton goes down to the region's local minimum), or where one
  // that started here did (a quartered pair's region holds its parent's centre: the
  // same basin, and on wrenchnut 48 of 64 polishes repeated an end that gained nothing).
  // The polishes are the upper bound's search only, so skipping one costs no certificate.
  bool explored(const PolishPoint& qa, const PolishPoint& qb) const;
  // A continuum's own witnesses (query/bounds/continuum.h) for node pair (na, nb) of two
  // faces: the point of one surface straight across from the other's representative
  // is a closest point of the continuum; polished onto its face and inside its trims,
  // the pair is at the continuum's distance, so the upper bound meets its floor at
  // once (grid points of two coaxial faces seldom face each other).
  void continuum_witness(int na, int nb);

 private:
  // Of the pairs i that asked(i, dist) admits, the one whose real points are nearer than
  // `dist`, which it lowers to theirs; -1 if none.
  template <class Asked>
  long nearest_reps(const std::vector<int>& pairs, Asked asked, double& dist) const;

  double d_ = INFINITY;
  Witness a_, b_;
  const Side &A, &B;
  DistanceStats& stats_;
  // Where the polishes started, and where they ended, both points: a local minimum of
  // the pair's distance, or the boundary point where the walk stopped.
  std::vector<std::pair<PolishPoint, PolishPoint>> starts_, ends_;
};

}  // namespace clearance
