// The second stage of a query (paper sec. 5.1-5.3, docs/ARCHITECTURE.md, "Refinement"): the traversal's
// leaf pairs become patch pairs with certified lower bounds (triangle distance minus
// both K, and the cheaper bounds of query/refinement/patch.h); each round quarters the patches of
// the pairs still open (K / 4), bounds the children and prunes those above `upper`,
// until upper - lower <= tolerance, a decision, or a cap. The patch corners and
// Newton from the most promising pairs' centres lower `upper` as it goes. A round's
// pair bounds are one call of the backend its size picks, on the patches flattened
// (compute::PatchSet) and held there for the whole refinement.
#pragma once

#include <memory>
#include <vector>

#include "query/refinement/patch.h"
#include "query/query.h"

namespace clearance {

class Refinement {
 public:
  // The leaf pairs' patches, made on the thread pool and bounded on a backend (those
  // whose leaves' discs part them go first, prepare/leaf_disc.h).
  Refinement(Query& q, const std::vector<int>& leaf_pairs);

  // Rounds until a stop, which it returns. `floor`: a lower bound of what the traversal
  // gave up or settled; `stop`: why the traversal stopped short of the leaves, if it
  // did (the refinement then only prunes what it has).
  // Its proof's floor: the certified lower bound of every pair (and of `floor`, and `upper`).
  StageProof run(double floor, StopReason stop);

  // K of the best leaf pair at the prepared resolution (the paper's Theorem 1 and 2).
  double theorem_k() const { return theorem_k_; }

 private:
  struct Pair {
    int a, b;      // patches of each side
    double lower;  // certified lower bound of their distance
  };
  // The leaf patches of these nodes of one side, into its patches and their records.
  void make_patches(const Side& s, const std::vector<int>& nodes, std::vector<Patch>& store, compute::PatchSet& set);
  // Lower bounds of list[from..], then their corners' upper bounds.
  void bound_pairs(std::vector<Pair>& list, size_t from);
  // The bounds of patch pairs (a0, b0, ...) with their face pairs' floors, on the backend
  // a batch this size picks, in slices between which the time limit is looked at; how
  // many were bounded before it passed comes back.
  size_t bound_on_backend(const std::vector<int>& pairs, const std::vector<double>& floors, std::vector<double>& out);
  void offer_corners(const Pair& p);
  void polish(const Pair& p);
  // One round's quarters of the open pairs (indices into pairs_); the next pairs.
  void split(const std::vector<int>& open);

  Query& q_;
  std::vector<Patch> pa_, pb_;  // patches of each side
  compute::PatchSet sa_, sb_;   // the same, flattened for the backends' bound
  std::unique_ptr<compute::HeldPatches> held_host_, held_device_;
  std::vector<Pair> pairs_;
  double lower_ = 0, theorem_k_ = 0;
};

}  // namespace clearance
