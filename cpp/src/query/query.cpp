#include "query/query.h"

#include <algorithm>
#include <cmath>

#include "compute/select.h"

namespace clearance {

namespace {

// Traversal pairs are 16 bytes with their min/max: the traversal may hold more of them than the refinement.
constexpr long kTraversalPairFactor = 8;
// Peak bytes per candidate pair, measured (a pin in its hole: 1M refined pairs
// took 113 MB, 240k traversal pairs 15 MB): a refined pair with its share of
// patches and clipped triangles; a traversal pair with its box distances and children.
constexpr double kBytesPerRefinedPair = 128, kBytesPerTraversalPair = 64;

double scene_size(const Side& a, const Side& b) {
  const compute::Box all = compute::box_union(a.world_box(), b.world_box());
  if (compute::box_is_empty(all)) return 1.0;
  const double dx = all.hi[0] - all.lo[0], dy = all.hi[1] - all.lo[1], dz = all.hi[2] - all.lo[2];
  return std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 1e-300);
}

// The largest coordinate magnitude of the scene: double rounding of points grows with
// it, whatever the shapes' size (two small parts 1e6 from the origin).
double scene_magnitude(const Side& a, const Side& b) {
  const compute::Box all = compute::box_union(a.world_box(), b.world_box());
  double m = 0;
  for (int k = 0; k < 3 && !compute::box_is_empty(all); ++k)
    m = std::max({m, std::fabs(double(all.lo[k])), std::fabs(double(all.hi[k]))});
  return std::isfinite(m) ? m : 0.0;
}

const Body& any_body(const Side& a, const Side& b) { return a.body() ? *a.body() : *b.body(); }

// The pair caps: max_pairs, lowered to fit the memory budget (a smaller budget stops
// sooner, with a wider certified interval).
long pair_cap(const DistanceRequest& req, long factor, double bytes_per_pair) {
  long cap = factor * req.max_pairs;
  if (req.memory_budget > 0) {
    const double n = req.memory_budget / bytes_per_pair;  // compared as a double: the budget may be huge
    if (n < double(cap)) cap = std::max(1L, long(n));
  }
  return cap;
}

double absolute_tolerance(const DistanceRequest& req, double size) {
  return req.tolerance >= 0 ? req.tolerance : req.relative_tolerance * size;
}

double decision_threshold(const DistanceRequest& req, double tolerance) {
  return req.minimum_clearance >= 0 ? std::max(req.minimum_clearance - tolerance, 2 * tolerance) : -1;
}

}  // namespace

QueryContext::QueryContext(const Side& a, const Side& b, const DistanceRequest& request)
    : A(a),
      B(b),
      req(request),
      backend(any_body(a, b).backend()),
      host(compute::host_backend()),
      size(scene_size(a, b)),
      magnitude(scene_magnitude(a, b)),
      margin(1e-13 * (size + magnitude)),
      allowance(a.allowance() + b.allowance()),
      tolerance(absolute_tolerance(request, size)),
      target(std::max(tolerance - 2 * allowance, 0.1 * tolerance)),
      X(decision_threshold(request, tolerance)),
      deciding(X >= 0),
      decide_at(deciding ? X + allowance : INFINITY),
      refinement_cap(pair_cap(request, 1, kBytesPerRefinedPair)),
      traversal_cap(pair_cap(request, kTraversalPairFactor, kBytesPerTraversalPair)) {}

Decision QueryContext::decide(double certified_lower, double model_upper) const {
  if (!deciding) return Decision::none;
  if (certified_lower >= X) return Decision::passes;
  return model_upper + 2 * allowance < X ? Decision::fails : Decision::none;
}

Query::Query(const Side& a, const Side& b, const DistanceRequest& request)
    : ctx(a, b, request), best(a, b, stats), floors(a, b, ctx.size, ctx.magnitude, ctx.margin) {
  stats.device = ctx.backend->name();
  stats.backend = ctx.backend->kind();
}

bool QueryContext::out_of_time() const { return req.time_limit > 0 && seconds() > req.time_limit; }

StopReason QueryContext::interrupted() const {
  if (out_of_time()) return StopReason::time_limit;
  if (req.cancelled && req.cancelled()) return StopReason::cancelled;
  return StopReason::none;
}

compute::Backend& QueryContext::backend_for(size_t pairs) const {
  return long(pairs) < req.device_min_pairs ? *host : *backend;
}

}  // namespace clearance
