#include "query/refinement/refinement.h"

#include <algorithm>
#include <atomic>
#include <unordered_map>

#include "compute/cpu/thread_pool.h"

namespace clearance {

namespace {

// Pairs polished from their centres per round: the most promising, by lower bound.
constexpr size_t kPolishesPerRound = 8;
// Leaf pairs from which the discs' test goes first: fewer are bounded as fast by the
// patches' own separating axes as the discs' two passes would part them (Table 3's
// 66-665 leaf pairs took 4% longer with them, wrenchnut's 5015-7096 30% less).
constexpr size_t kDiscPairs = 1024;
// Pairs bounded on the host between two looks at the clock: a few milliseconds.
constexpr size_t kSlicePairs = 4096;

// A patch's size for the split: its corners' spread and its deviation.
double extent(const Patch& p) {
  double e = 0;
  for (const Vec3& c : p.corner) e = std::max(e, norm(c - p.corner[0]));
  return e + p.k;
}

// From the centre of a patch, within the patch grown by half its size each way.
PolishPoint near_patch(const Side& s, const Patch& x) {
  const ParamRect& r = x.rect;
  PolishPoint q{s.body(), x.face, {0.5 * (r.s0 + r.s1), 0.5 * (r.t0 + r.t1)}, x.corner[0]};
  const double hs = 0.5 * (r.s1 - r.s0), ht = 0.5 * (r.t1 - r.t0);
  q.region = {r.s0 - hs, r.s1 + hs, r.t0 - ht, r.t1 + ht};
  return q;
}

// Each leaf node of one side once: `nodes`, and per leaf pair, its node's place there.
std::vector<int> distinct_nodes(const std::vector<int>& leaf_pairs, int side, std::vector<int>& nodes) {
  std::unordered_map<int, int> seen;
  std::vector<int> index(leaf_pairs.size() / 2);
  for (size_t i = 0; i < index.size(); ++i) {
    const auto [it, fresh] = seen.emplace(leaf_pairs[2 * i + side], int(nodes.size()));
    if (fresh) nodes.push_back(leaf_pairs[2 * i + side]);
    index[i] = it->second;
  }
  return index;
}

}  // namespace

// The cheapest test first: pairs whose leaves' discs lie apart by more than the cutoff go
// before they become patches (most pairs of tilted cells, whose boxes overlap); the
// survivors' nodes become patches, made on the thread pool (a boundary leaf's pieces
// are placed, the costly part), and their pairs are bounded.
Refinement::Refinement(Query& q, const std::vector<int>& leaf_pairs) : q_(q) {
  std::vector<int> na, nb;
  const std::vector<int> ia = distinct_nodes(leaf_pairs, 0, na), ib = distinct_nodes(leaf_pairs, 1, nb);
  std::vector<char> keep(ia.size(), 1);
  if (ia.size() >= kDiscPairs) {
    std::vector<PlacedDisc> da(na.size()), db(nb.size());
    compute::run_chunks(int(na.size() + nb.size()), 64, [&](int begin, int end) {
      for (int k = begin; k < end; ++k)
        if (k < int(na.size())) da[k] = q.ctx.A.leaf_disc(na[k]);
        else db[k - na.size()] = q.ctx.B.leaf_disc(nb[k - na.size()]);
    });
    const double cutoff = q.cutoff();
    compute::run_chunks(int(ia.size()), 256, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) keep[i] = !(disc_gap(da[ia[i]], db[ib[i]]) - q.ctx.margin > cutoff);
    });
  }
  std::vector<int> patch_a(na.size(), -1), patch_b(nb.size(), -1), used_a, used_b;
  for (size_t i = 0; i < ia.size(); ++i) {
    if (!keep[i]) continue;
    if (patch_a[ia[i]] < 0) { patch_a[ia[i]] = int(used_a.size()); used_a.push_back(na[ia[i]]); }
    if (patch_b[ib[i]] < 0) { patch_b[ib[i]] = int(used_b.size()); used_b.push_back(nb[ib[i]]); }
    pairs_.push_back({patch_a[ia[i]], patch_b[ib[i]], 0});
  }
  if (q.floors.surfaces()) {  // the bound reads them only then
    sa_.surfaces = surface_records(q.ctx.A.body());
    sb_.surfaces = surface_records(q.ctx.B.body());
  }
  make_patches(q.ctx.A, used_a, pa_, sa_);
  make_patches(q.ctx.B, used_b, pb_, sb_);
  bound_pairs(pairs_, 0);
  double low = INFINITY;
  for (const Pair& p : pairs_)
    if (p.lower < low) { low = p.lower; theorem_k_ = pa_[p.a].k + pb_[p.b].k; }
}

void Refinement::make_patches(const Side& s, const std::vector<int>& nodes, std::vector<Patch>& store,
                              compute::PatchSet& set) {
  store.resize(nodes.size());
  compute::run_chunks(int(nodes.size()), 16, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) store[k] = s.leaf_patch(nodes[k]);
  });
  for (const Patch& p : store) append_record(p, set);
}

void Refinement::offer_corners(const Pair& p) {
  UpperBound& best = q_.best;
  if (p.lower > best.d()) return;  // no corner pair can beat the best
  Patch &x = pa_[p.a], &y = pb_[p.b];
  const int ca = q_.ctx.A.corners_on_face(x), cb = q_.ctx.B.corners_on_face(y);
  for (int i = 0; i < 4; ++i) {
    if (!(ca >> i & 1)) continue;
    for (int j = 0; j < 4; ++j) {
      if (!(cb >> j & 1)) continue;
      const double d = norm(x.corner[i] - y.corner[j]);
      if (d < best.d())
        best.offer(d, q_.ctx.A.witness(x.face, x.corner_st(i), x.corner[i]),
                   q_.ctx.B.witness(y.face, y.corner_st(j), y.corner[j]));
    }
  }
}

size_t Refinement::bound_on_backend(const std::vector<int>& pairs, const std::vector<double>& floors,
                                    std::vector<double>& out) {
  const size_t n = floors.size();
  compute::Backend& be = q_.ctx.backend_for(n);
  const bool host = &be == q_.ctx.host.get();
  std::unique_ptr<compute::HeldPatches>& held = host ? held_host_ : held_device_;
  if (!held) held = be.hold_patches(sa_, sb_);
  compute::PatchPairArgs args{};
  const Body *a = q_.ctx.A.body(), *b = q_.ctx.B.body();
  for (int k = 0; k < 9; ++k) {
    args.frame_a[k] = a ? a->placement()[k] : 0.0;
    args.frame_b[k] = b ? b->placement()[k] : 0.0;
  }
  args.margin = q_.ctx.margin;
  args.cutoff = q_.cutoff();
  args.settles = args.cutoff - q_.ctx.target;
  args.surfaces = q_.floors.surfaces();
  // A device takes the batch whole: a launch costs more than a look at the clock saves.
  if (!host || n <= kSlicePairs) {
    if (q_.ctx.out_of_time()) return 0;
    be.patch_pair_bounds(*held, pairs, floors, args, out);
    return n;
  }
  out.resize(n);
  std::vector<int> part_pairs;
  std::vector<double> part_floors, got;
  size_t done = 0;
  while (done < n && !q_.ctx.out_of_time()) {
    const size_t m = std::min(kSlicePairs, n - done);
    part_pairs.assign(pairs.begin() + 2 * done, pairs.begin() + 2 * (done + m));
    part_floors.assign(floors.begin() + done, floors.begin() + done + m);
    be.patch_pair_bounds(*held, part_pairs, part_floors, args, got);
    std::copy(got.begin(), got.end(), out.begin() + done);
    done += m;
  }
  return done;
}

// The face pairs' floors on the host (cached per face pair), the bounds on a backend
// (kernels/shared/patch_bound.h patch_pair_bound: a floor that settles its pair stands),
// with `best` as it was before the batch; the corners where a pair can still beat it
// after. Every pair keeps at least its parent's bound, and those the time limit leaves
// unbounded just that.
void Refinement::bound_pairs(std::vector<Pair>& list, size_t from) {
  const size_t n = list.size() - from;
  const double needed = q_.floor_needed();
  std::vector<int> pairs(2 * n);
  std::vector<double> floors(n), bound;
  for (size_t i = 0; i < n; ++i) {
    const Pair& p = list[from + i];
    pairs[2 * i] = p.a;
    pairs[2 * i + 1] = p.b;
    floors[i] = q_.floors(pa_[p.a].face, pb_[p.b].face, needed);
  }
  const size_t done = bound_on_backend(pairs, floors, bound);
  for (size_t i = 0; i < done; ++i) list[from + i].lower = std::max(list[from + i].lower, bound[i]);
  q_.stats.pairs_bounded += long(done);
  for (size_t i = 0; i < n; ++i) offer_corners(list[from + i]);
}

void Refinement::polish(const Pair& p) {
  const PolishPoint qa = near_patch(q_.ctx.A, pa_[p.a]), qb = near_patch(q_.ctx.B, pb_[p.b]);
  if (!q_.best.explored(qa, qb)) q_.best.polish_from(qa, qb);
}

StageProof Refinement::run(double floor, StopReason stop) {
  const UpperBound& best = q_.best;
  for (int round = 0;; ++round) {
    // Prune, and the certified lower bound: pruned pairs lie above `upper` already.
    std::vector<Pair> live;
    lower_ = std::min(q_.cutoff(), floor);  // what the traversal gave up or settled bounds too
    for (const Pair& p : pairs_)
      if (p.lower <= q_.cutoff()) { live.push_back(p); lower_ = std::min(lower_, p.lower); }
    pairs_.swap(live);
    if (best.d() - lower_ <= q_.ctx.target) { stop = StopReason::tolerance_met; break; }
    if (q_.decided(lower_)) { stop = StopReason::decided; break; }
    if (stop != StopReason::none) break;  // the traversal's, or the pair cap of the last round
    if (round >= q_.ctx.req.max_refinements) { stop = StopReason::refinement_cap; break; }
    if ((stop = q_.ctx.interrupted()) != StopReason::none) break;
    // Only pairs whose lower bound is more than the tolerance below `upper` need
    // refining; the others already bound the minimum well enough and stay as they are.
    const double settle = best.d() - q_.ctx.target;
    std::vector<int> open;
    for (size_t i = 0; i < pairs_.size(); ++i)
      if (pairs_[i].lower < settle) open.push_back(int(i));
    // Polish the most promising pairs from their centres.
    const size_t np = std::min(open.size(), kPolishesPerRound);
    std::partial_sort(open.begin(), open.begin() + np, open.end(),
                      [&](int x, int y) { return pairs_[x].lower < pairs_[y].lower; });
    for (size_t k = 0; k < np; ++k) polish(pairs_[open[k]]);
    split(open);
    ++q_.stats.refinements;
    if (long(pairs_.size()) > q_.ctx.refinement_cap) stop = StopReason::refinement_pair_cap;
  }
  if (!pairs_.empty() && stop != StopReason::decided) {  // a last polish of the best pair
    polish(*std::min_element(pairs_.begin(), pairs_.end(), [](const Pair& x, const Pair& y) { return x.lower < y.lower; }));
    if (best.d() - lower_ <= q_.ctx.target) stop = StopReason::tolerance_met;
  }
  return {lower_, stop};
}

// Splits the larger patch of every open pair, each patch at most once per round.
// Where a surface deviation K makes most of the pair's gap to `upper`, splitting its
// patch is what tightens the bound, and it is split the way that lowers K most per
// piece (split_patch, follow_deviation: an extrusion across its profile only);
// splitting the other side would only multiply the pairs. Otherwise the larger patch
// is quartered: its size is what keeps the bound low (a trim's clip, a box), and a
// patch halved one way only would stay as long as it was.
void Refinement::split(const std::vector<int>& open) {
  struct Split {
    bool side_a, follow_deviation;
    int patch, first = 0, n = -1;  // n < 0: not split (the time limit came first)
    Patch q[4];
  };
  const double upper = q_.best.d();
  std::vector<Split> splits;
  std::vector<int> split_of_a(pa_.size(), -1), split_of_b(pb_.size(), -1), split_of(open.size());
  for (size_t n = 0; n < open.size(); ++n) {
    const Pair& p = pairs_[open[n]];
    const double ka = pa_[p.a].k, kb = pb_[p.b].k;
    const bool by_k = std::max(ka, kb) >= 0.5 * (upper - p.lower);
    const bool side_a = q_.ctx.A.can_split() &&
                        (!q_.ctx.B.can_split() || (by_k ? ka >= kb : extent(pa_[p.a]) >= extent(pb_[p.b])));
    int& at = side_a ? split_of_a[p.a] : split_of_b[p.b];
    if (at < 0) {
      at = int(splits.size());
      splits.push_back({side_a, by_k, side_a ? p.a : p.b});
    }
    splits[at].follow_deviation = splits[at].follow_deviation && by_k;  // any pair that needs it smaller: quarters
    split_of[n] = at;
  }
  std::atomic<bool> late{false};
  compute::run_chunks(int(splits.size()), 4, [&](int begin, int end) {
    if (late || q_.ctx.out_of_time()) { late = true; return; }  // the rest stay as they are: their bounds hold
    for (int k = begin; k < end; ++k) {
      Split& x = splits[k];
      x.n = (x.side_a ? q_.ctx.A : q_.ctx.B).split(x.side_a ? pa_[x.patch] : pb_[x.patch], x.q, x.follow_deviation);
    }
  });
  for (Split& x : splits) {
    std::vector<Patch>& store = x.side_a ? pa_ : pb_;
    x.first = int(store.size());
    for (int k = 0; k < x.n; ++k) {
      store.push_back(x.q[k]);
      append_record(x.q[k], x.side_a ? sa_ : sb_);
    }
  }
  std::vector<Pair> next;
  std::vector<char> is_open(pairs_.size(), 0);
  for (int i : open) is_open[i] = 1;
  for (size_t i = 0; i < pairs_.size(); ++i)
    if (!is_open[i]) next.push_back(pairs_[i]);
  const size_t settled = next.size();
  std::vector<Pair> unsplit;  // not split when time ran out mid-round: their bounds stay valid
  for (size_t n = 0; n < open.size(); ++n) {
    const Pair& p = pairs_[open[n]];
    const Split& x = splits[split_of[n]];
    if (x.n < 0) { unsplit.push_back(p); continue; }
    // A child starts with its parent's bound, which holds for any part of the parent.
    for (int k = 0; k < x.n; ++k) next.push_back(x.side_a ? Pair{x.first + k, p.b, p.lower} : Pair{p.a, x.first + k, p.lower});
  }
  bound_pairs(next, settled);
  next.insert(next.end(), unsplit.begin(), unsplit.end());
  pairs_.swap(next);
}

}  // namespace clearance
