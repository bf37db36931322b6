// Certified distance (paper sec. 3.1 and 5.1-5.4, docs/ARCHITECTURE.md, "A query"):
//  1. traversal: breadth-first over both hierarchies at once, one frontier for
//     all face pairs, one box-pair launch per level; pairs whose box distance
//     exceeds the best upper bound are dropped (stream compaction), the rest
//     expand to their 4x4 children pairs;
//  2. refinement: surviving leaf pairs become patch pairs with certified lower
//     bounds (triangle distance minus both K); patches are quartered (K / 4)
//     and pruned until upper - lower <= tolerance;
//  3. upper bounds come only from real surface points inside the trims (grid
//     points, patch corners, Newton-polished pairs), so `upper` is the distance
//     of the two witnesses (query/witness/upper_bound.h).
// A query is these stages' calls on a Query (query/query.h), the state they share,
// and finalize(), which alone makes their proofs the result;
// a query point and a body are two node types of one Side interface (query/side.h).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "clearance/distance.h"
#include "clearance/errors.h"
#include "compute/motion.h"
#include "compute/select.h"
#include "prepare/body.h"
#include "query/traversal/hierarchy_traversal.h"
#include "query/query.h"
#include "query/refinement/refinement.h"
#include "query/side.h"

namespace clearance {

const char* describe(Decision decision) {
  switch (decision) {
    case Decision::none: return "";
    case Decision::passes: return "pass";
    case Decision::fails: return "fail";
  }
  return "";
}

const char* describe(StopReason reason) {
  switch (reason) {
    case StopReason::none: return "";
    case StopReason::tolerance_met: return "tolerance met";
    case StopReason::decided: return "decided";
    case StopReason::refinement_cap: return "refinement cap";
    case StopReason::traversal_pair_cap: return "pair cap in the traversal";
    case StopReason::refinement_pair_cap: return "pair cap in the refinement";
    case StopReason::time_limit: return "time limit";
    case StopReason::cancelled: return "cancelled";
    case StopReason::faces_left_out: return "faces left out";
    case StopReason::approximation_allowance: return "approximation allowance";
    case StopReason::witness_moved: return "witness moved onto its face";
  }
  return "";
}

namespace {

using compute::Box;

// A lower bound of the distance between what one side's model left out (faces that
// could not be converted) and anything of the other side: their boxes' gap.
// Infinite when nothing was left out.
double left_out_floor(const Side& A, const Side& B) {
  double floor = INFINITY;
  const std::vector<Box> la = A.left_out_boxes(), lb = B.left_out_boxes();
  const Box wa = A.world_box(), wb = B.world_box();
  for (const Box& x : la) {
    floor = std::min(floor, box_gap(x, wb));
    for (const Box& y : lb) floor = std::min(floor, box_gap(x, y));
  }
  for (const Box& y : lb) floor = std::min(floor, box_gap(y, wa));
  return floor;
}

// The one place where a query's stage results become its answer: the model's
// interval, widened by the approximations' allowances and never above what the
// left-out faces' boxes allow; the stop reason as the user needs it; the decision.
DistanceResult finalize(const Query& q, const TraversalOutcome& traversal, const StageProof& refinement, double theorem_k) {
  const QueryContext& c = q.ctx;
  DistanceResult res;
  res.stats = q.stats;
  res.tolerance = c.tolerance;
  const double left_out = left_out_floor(c.A, c.B);
  const double lower = std::min({refinement.floor, q.best.d(), traversal.floor, traversal.settled});
  res.lower = std::min(std::max(0.0, lower - c.allowance), left_out);
  res.upper = q.best.d();
  res.w1 = q.best.a();
  res.w2 = q.best.b();
  c.A.name_element(res.w1);
  c.B.name_element(res.w2);
  res.tolerance_reached = res.upper - res.lower <= res.tolerance;
  res.decision = c.decide(res.lower, res.upper);
  // Why it stopped: the refinement's reason, unless what the traversal gave up is
  // what kept the tolerance from being met; a decision that met the tolerance anyway
  // met it; faces left out or the approximations' allowance where they are what
  // keeps it from being met.
  res.stop = refinement.stop;
  if (traversal.floor < INFINITY && !res.tolerance_reached && traversal.stop != StopReason::decided)
    res.stop = traversal.stop;
  if (res.tolerance_reached && res.stop == StopReason::decided) res.stop = StopReason::tolerance_met;
  if (!res.tolerance_reached && left_out < res.upper) res.stop = StopReason::faces_left_out;
  else if (!res.tolerance_reached && c.allowance > 0 && res.stop == StopReason::tolerance_met)
    res.stop = StopReason::approximation_allowance;
  res.theorem1_bound = theorem_k;
  res.theorem2_bound = std::sqrt(4 * theorem_k * res.upper + theorem_k * theorem_k);
  res.stats.t_total = c.seconds();
  return res;
}

// The request's seed (a face and parameters on each body) as the first incumbent:
// Newton from there, kept where it ends on both faces (UpperBound::polish_from).
void start_from_seed(Query& q, const DistanceRequest& req) {
  const Body* a = q.ctx.A.body();
  const Body* b = q.ctx.B.body();
  auto valid = [](const Body* x, int face) { return x && face >= 0 && face < int(x->model().faces.size()); };
  if (!valid(a, req.seed_face_a) || !valid(b, req.seed_face_b)) return;
  q.best.polish_from({a, req.seed_face_a, req.seed_st_a, {}}, {b, req.seed_face_b, req.seed_st_b, {}});
}

// The stages in turn, then finalize.
DistanceResult run(const Side& A, const Side& B, const DistanceRequest& req) {
  Query q(A, B, req);
  start_from_seed(q, req);
  const TraversalOutcome traversal = traverse_hierarchies(q);
  const StageTimer timer(q.stats);
  Refinement refinement(q, traversal.leaf_pairs);
  const StageProof proof = refinement.run(std::min(traversal.floor, traversal.settled), traversal.stop);
  q.stats.t_refine = timer.seconds();
  return finalize(q, traversal, proof, refinement.theorem_k());
}

// A query whose device fails mid-way runs again on the CPU backend, when every
// body in it was prepared for the default device (fall_back_to_cpu). The bodies
// are caches of their models: moving them to another backend changes no answer,
// hence the const_cast.
DistanceResult run_with_fallback(const Side& A, const Side& B, const DistanceRequest& request) {
  return compute::retry_on_cpu([&] { return run(A, B, request); }, [&](const std::string& why) {
    for (const Side* s : {&A, &B})
      if (s->body() && !fall_back_to_cpu(const_cast<Body&>(*s->body()), why)) return false;
    return true;
  });
}

}  // namespace

DistanceResult distance(const Body& a, const Body& b, const DistanceRequest& request) {
  return run_with_fallback(BodySide(a), BodySide(b), request);
}

DistanceResult distance(const Vec3& point, const Body& b, const DistanceRequest& request) {
  return run_with_fallback(PointSide(point), BodySide(b), request);
}

}  // namespace clearance
