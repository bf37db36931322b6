// The traversal driver (query/traversal/traversal.h) with a node type of its own: two binary
// trees over intervals of the line. It must hand on exactly the leaf pairs within the
// cutoff (brute force over all leaf pairs), stop where the node type says, and give
// up before a level that the node type refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "query/traversal/traversal.h"

namespace clearance::test {

namespace {

// A complete binary tree over `leaves` intervals; node n's children are 2n+1, 2n+2.
struct IntervalTree {
  std::vector<double> lo, hi;
  int first_leaf;

  IntervalTree(const std::vector<std::pair<double, double>>& leaves) {
    const int n = int(leaves.size());  // a power of two
    first_leaf = n - 1;
    lo.assign(2 * n - 1, INFINITY);
    hi.assign(2 * n - 1, -INFINITY);
    for (int i = 0; i < n; ++i) std::tie(lo[first_leaf + i], hi[first_leaf + i]) = leaves[i];
    for (int k = first_leaf - 1; k >= 0; --k) {
      lo[k] = std::min(lo[2 * k + 1], lo[2 * k + 2]);
      hi[k] = std::max(hi[2 * k + 1], hi[2 * k + 2]);
    }
  }
  bool leaf(int n) const { return n >= first_leaf; }
  std::vector<int> children(int n) const { return leaf(n) ? std::vector<int>{n} : std::vector<int>{2 * n + 1, 2 * n + 2}; }
};

double gap(const IntervalTree& a, int x, const IntervalTree& b, int y) {
  return std::max({0.0, a.lo[x] - b.hi[y], b.lo[y] - a.hi[x]});
}

class IntervalTraversal : public PairTraversal {
 public:
  IntervalTraversal(const IntervalTree& a, const IntervalTree& b, double cutoff) : a_(a), b_(b), cutoff_(cutoff) {}
  std::set<std::pair<int, int>> leaves;
  int levels = 0;
  int stop_at_level = -1;  // can_stop says yes at this level
  long max_pairs = 1 << 30;

  void lower_bounds(const std::vector<int>& pairs, std::vector<compute::MinMax>& mm) override {
    ++levels;
    mm.clear();
    for (size_t i = 0; i < pairs.size(); i += 2) mm.push_back({float(gap(a_, pairs[i], b_, pairs[i + 1])), INFINITY});
  }
  bool can_stop(const std::vector<int>&, const std::vector<compute::MinMax>&) override { return levels == stop_at_level; }
  void prune(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, std::vector<int>& kept) override {
    kept.clear();
    for (size_t i = 0; i < mm.size(); ++i)
      if (mm[i].min <= cutoff_) kept.insert(kept.end(), {pairs[2 * i], pairs[2 * i + 1]});
  }
  bool is_leaf_pair(int x, int y) const override { return a_.leaf(x) && b_.leaf(y); }
  void on_leaf(int x, int y) override { EXPECT_TRUE(leaves.insert({x, y}).second) << "a leaf pair handed on twice"; }
  void children(const std::vector<int>& inner, std::vector<int>& out) override {
    out.clear();
    for (size_t i = 0; i < inner.size(); i += 2)
      for (int u : a_.children(inner[i]))
        for (int v : b_.children(inner[i + 1])) out.insert(out.end(), {u, v});
  }
  // Every pair of the next level lies at least `floor` apart: the floor a traversal
  // that gives up there keeps.
  bool give_up(const std::vector<int>& next, const std::vector<compute::MinMax>& mm) override {
    double floor = INFINITY;
    for (const compute::MinMax& x : mm) floor = std::min(floor, double(x.min));
    for (size_t i = 0; i < next.size(); i += 2) EXPECT_LE(floor, float(gap(a_, next[i], b_, next[i + 1])));
    floors.push_back(floor);
    return long(next.size() / 2) > max_pairs;
  }
  std::vector<double> floors;

 private:
  const IntervalTree &a_, &b_;
  double cutoff_;
};

std::vector<std::pair<double, double>> random_intervals(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(0, 100), width(0, 2);
  std::vector<std::pair<double, double>> out;
  for (int i = 0; i < n; ++i) {
    const double x = at(rng);
    out.push_back({x, x + width(rng)});
  }
  return out;
}

}  // namespace

TEST(Traversal, HandsOnExactlyTheLeafPairsWithinTheCutoff) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    // Trees of different depths: a leaf of the shallower pairs with the other's children.
    const IntervalTree a(random_intervals(16, rng)), b(random_intervals(trial % 2 ? 64 : 16, rng));
    const double cutoff = 0.5 * trial;
    IntervalTraversal t(a, b, cutoff);
    traverse(t, {0, 0});
    std::set<std::pair<int, int>> expected;
    for (int x = a.first_leaf; x < int(a.lo.size()); ++x)
      for (int y = b.first_leaf; y < int(b.lo.size()); ++y)
        if (float(gap(a, x, b, y)) <= cutoff) expected.insert({x, y});
    EXPECT_EQ(t.leaves, expected) << "trial " << trial;
    EXPECT_GT(expected.size(), 0u) << "trial " << trial;  // the cutoffs are wide enough to keep some
  }
}

TEST(Traversal, StopsAndGivesUpWhereTheNodeTypeSays) {
  std::mt19937 rng(8);
  const IntervalTree a(random_intervals(32, rng)), b(random_intervals(32, rng));
  IntervalTraversal stopped(a, b, 1e9);
  stopped.stop_at_level = 3;
  traverse(stopped, {0, 0});
  EXPECT_EQ(stopped.levels, 3);
  EXPECT_TRUE(stopped.leaves.empty());
  IntervalTraversal capped(a, b, 1e9);
  capped.max_pairs = 16;  // level 3 would hold 16 pairs, level 4 64
  traverse(capped, {0, 0});
  EXPECT_EQ(capped.levels, 3);
  EXPECT_TRUE(capped.leaves.empty());
  ASSERT_EQ(capped.floors.size(), 3u);
  EXPECT_TRUE(std::is_sorted(capped.floors.begin(), capped.floors.end())) << "a deeper level's floor is no lower";
  IntervalTraversal all(a, b, 1e9);
  traverse(all, {0, 0});
  EXPECT_EQ(all.levels, 6);  // 32 leaves: 5 levels above them
  EXPECT_EQ(all.leaves.size(), 32u * 32u);
}

}  // namespace clearance::test
