// The face-level broadphase (prepare/face_tree.h, query/traversal/broadphase.h): the faces' tree
// holds every face once with boxes that enclose their children's at every placement,
// and the broadphase hands the hierarchy every face pair that can hold a point pair
// nearer than its upper bound (brute force over all face pairs: their boxes, and
// dense samples of the exact faces).
#include <functional>
#include <set>

#include "clearance/distance.h"
#include "clearance/trims.h"
#include "compute_util.h"
#include "query/traversal/broadphase.h"
#include "query/refinement/patch.h"

namespace clearance::test {

namespace {

std::vector<std::shared_ptr<Body>> picked_bodies() {
  std::vector<std::shared_ptr<Body>> out;
  for (const auto& s : generated_shapes())
    if (s.name == "filleted_block" || s.name == "sphere_cylinder_fuse" || s.name == "block_with_hole")
      out.push_back(prepare_on(brep::model_from_shape(s.shape), "cpu"));
  return out;
}

bool encloses(const compute::Box& outer, const compute::Box& inner) {
  for (int k = 0; k < 3; ++k)
    if (!(outer.lo[k] <= inner.lo[k] && inner.hi[k] <= outer.hi[k])) return false;
  return true;
}

// The least distance between samples inside the trims of two faces, both placed.
double sampled_gap(const Body& a, int fa, const Body& b, int fb, int n) {
  auto samples = [n](const Body& body, int fi) {
    std::vector<Vec3> out;
    const Face& f = body.model().faces[fi];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 st{f.surface.u_min() + (f.surface.u_max() - f.surface.u_min()) * i / n,
                      f.surface.v_min() + (f.surface.v_max() - f.surface.v_min()) * j / n};
        if (inside_trims(f, st)) out.push_back(placed_point(body, fi, st.x, st.y));
      }
    return out;
  };
  double d = INFINITY;
  for (const Vec3& p : samples(a, fa))
    for (const Vec3& q : samples(b, fb)) d = std::min(d, norm(p - q));
  return d;
}

}  // namespace

TEST(Broadphase, FaceTreeHoldsEveryFaceOnceInEnclosingBoxes) {
  std::mt19937 rng(3);
  int deep = 0;  // trees of more than one level
  for (const auto& body : picked_bodies()) {
    for (int k = 0; k < 3; ++k) {
      set_placement(*body, random_motion(rng, 40));
      const FaceTree& t = body->hierarchy().face_tree;
      std::vector<int> roots;  // each face's root whose box holds something (a kept leaf)
      for (const FaceGrid& g : body->hierarchy().faces)
        if (!compute::box_is_empty(body->hierarchy().placed[g.level_offset.back()])) roots.push_back(g.level_offset.back());
      ASSERT_EQ(t.leaves, int(roots.size()));
      deep += t.leaves > 4;
      std::multiset<int> reached;
      std::function<void(int)> walk = [&](int n) {
        if (n < t.leaves) {
          reached.insert(t.root[n]);
          EXPECT_TRUE(encloses(t.boxes[n], body->hierarchy().placed[t.root[n]]));
          return;
        }
        for (int c = 0; c < 4 && t.children[4 * n + c] >= 0; ++c) {
          EXPECT_LT(t.children[4 * n + c], n) << "children come before their parent";
          EXPECT_TRUE(encloses(t.boxes[n], t.boxes[t.children[4 * n + c]]));
          walk(t.children[4 * n + c]);
        }
      };
      walk(t.top());
      EXPECT_EQ(reached, std::multiset<int>(roots.begin(), roots.end()));
    }
  }
  EXPECT_GT(deep, 0) << "trees of one level test little";
}

TEST(Broadphase, KeepsEveryFacePairNearerThanItsUpperBound) {
  const auto bodies = picked_bodies();
  std::mt19937 rng(8);
  long checked = 0, pruned = 0;
  for (const auto& a : bodies)
    for (const auto& b : bodies) {
      if (a == b) continue;
      for (int k = 0; k < 2; ++k) {
        set_placement(*b, random_motion(rng, 40));
        const BodySide A(*a), B(*b);
        const DistanceRequest req;
        Query q(A, B, req);
        const std::vector<int> out = broadphase_face_pairs(q);
        std::set<std::pair<int, int>> kept;
        for (size_t i = 0; i < out.size(); i += 2) kept.insert({out[i], out[i + 1]});
        EXPECT_EQ(kept.size(), out.size() / 2) << "a face pair handed on twice";
        const double upper = q.best.d();
        ASSERT_TRUE(std::isfinite(upper)) << "the faces' real points gave no upper bound";
        for (int x : A.roots())
          for (int y : B.roots()) {
            ++checked;
            const compute::MinMax mm = compute::box_box_minmax(a->hierarchy().placed[x], b->hierarchy().placed[y]);
            if (mm.min <= upper) {
              EXPECT_TRUE(kept.count({x, y})) << "root pair " << x << "/" << y << " within the cutoff";
            }
            if (!kept.count({x, y})) {
              ++pruned;
              const int fa = A.face_of_node(x), fb = B.face_of_node(y);
              EXPECT_GE(sampled_gap(*a, fa, *b, fb, 8), upper) << "faces " << fa << "/" << fb << " dropped";
            }
          }
        // The broadphase's upper bound is a real pair's distance: the full query's is no larger.
        EXPECT_LE(distance(*a, *b).upper, upper);
      }
    }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(pruned, checked / 4) << "the broadphase pruned little";
}

// Queries through the broadphase (DistanceRequest::broadphase_face_pairs = 0) and with
// every face pair as a root certify the same distance, body to body and point to body.
TEST(Broadphase, QueriesThroughItAgreeWithAllFacePairs) {
  const auto bodies = picked_bodies();
  std::mt19937 rng(6);
  DistanceRequest through, all;
  through.broadphase_face_pairs = 0;
  all.broadphase_face_pairs = 1L << 40;
  for (const auto& a : bodies)
    for (const auto& b : bodies) {
      if (a == b) continue;
      set_placement(*b, random_motion(rng, 40));
      const DistanceResult x = distance(*a, *b, through), y = distance(*a, *b, all);
      EXPECT_GT(x.stats.broadphase_pairs, 0);
      EXPECT_EQ(y.stats.broadphase_pairs, 0);
      EXPECT_TRUE(x.tolerance_reached && y.tolerance_reached);
      EXPECT_LE(x.lower, y.upper);
      EXPECT_LE(y.lower, x.upper);
      const Vec3 p{double(rng() % 50) - 25, double(rng() % 50) - 25, double(rng() % 50) - 25};
      const DistanceResult px = distance(p, *b, through), py = distance(p, *b, all);
      EXPECT_GT(px.stats.broadphase_pairs, 0);
      EXPECT_LE(px.lower, py.upper);
      EXPECT_LE(py.lower, px.upper);
    }
}

}  // namespace clearance::test
