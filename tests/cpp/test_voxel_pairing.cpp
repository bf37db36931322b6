// Voxel pairing keeps every face pair that holds points closer than the cutoff:
// checked against dense samples of the exact faces, at random placements.
#include <set>

#include "clearance/distance.h"
#include "clearance/trims.h"
#include "compute_util.h"
#include "query/refinement/patch.h"
#include "query/traversal/voxel_pairing.h"

namespace clearance::test {

namespace {
// Samples inside the trims of every face, placed.
std::vector<std::vector<Vec3>> face_samples(const Body& b, int n) {
  std::vector<std::vector<Vec3>> out(b.model().faces.size());
  for (size_t fi = 0; fi < b.model().faces.size(); ++fi) {
    const Face& f = b.model().faces[fi];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 st{f.surface.u_min() + (f.surface.u_max() - f.surface.u_min()) * i / n,
                      f.surface.v_min() + (f.surface.v_max() - f.surface.v_min()) * j / n};
        if (inside_trims(f, st)) out[fi].push_back(placed_point(b, int(fi), st.x, st.y));
      }
  }
  return out;
}
}  // namespace

TEST(VoxelPairing, CandidatesHoldEveryCloseFacePair) {
  const auto shapes = generated_shapes();
  std::vector<TopoDS_Shape> picks;
  for (const auto& s : shapes)
    if (s.name == "filleted_block" || s.name == "sphere_cylinder_fuse" || s.name == "block_with_hole") picks.push_back(s.shape);
  std::mt19937 rng(21);
  long checked = 0, pruned = 0;
  for (size_t i = 0; i < picks.size(); ++i)
    for (size_t j = 0; j < picks.size(); ++j) {
      auto a = prepare_on(brep::model_from_shape(picks[i]), "cpu"), b = prepare_on(brep::model_from_shape(picks[j]), "cpu");
      for (int k = 0; k < 3; ++k) {
        set_placement(*b, random_motion(rng, 40));
        const double upper = 1.3 * distance(*a, *b).upper + 1.0;  // wider than needed: more pairs to check
        const auto cand = candidate_face_pairs(*a, *b, upper, 1 << 24);
        const std::set<std::pair<int, int>> kept(cand.begin(), cand.end());
        const auto sa = face_samples(*a, 24), sb = face_samples(*b, 24);
        for (size_t fa = 0; fa < sa.size(); ++fa)
          for (size_t fb = 0; fb < sb.size(); ++fb) {
            double d = INFINITY;
            for (const Vec3& p : sa[fa])
              for (const Vec3& q : sb[fb]) d = std::min(d, norm(p - q));
            ++checked;
            if (d < upper) {
              EXPECT_TRUE(kept.count({int(fa), int(fb)})) << "faces " << fa << "/" << fb << " at " << d << " < " << upper;
            }
          }
        pruned += long(sa.size() * sb.size()) - long(cand.size());
      }
    }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(pruned, 0) << "the voxel stage pruned nothing";
}

// The query with voxel pairing first (DistanceRequest::voxel_face_pairs = 0, as for
// bodies of more than a thousand faces each) certifies the same distance as the one
// that sends every root pair to the hierarchy.
TEST(VoxelPairing, QueriesThroughTheVoxelStageAgree) {
  const auto shapes = generated_shapes();
  std::vector<TopoDS_Shape> picks;
  for (const auto& s : shapes)
    if (s.name == "filleted_block" || s.name == "block_with_hole") picks.push_back(s.shape);
  ASSERT_EQ(picks.size(), 2u);
  auto a = prepare_on(brep::model_from_shape(picks[0]), "cpu"), b = prepare_on(brep::model_from_shape(picks[1]), "cpu");
  std::mt19937 rng(5);
  DistanceRequest voxels;
  voxels.voxel_face_pairs = 0;
  for (int k = 0; k < 4; ++k) {
    set_placement(*b, random_motion(rng, 40));
    const DistanceResult direct = distance(*a, *b), staged = distance(*a, *b, voxels);
    EXPECT_GT(staged.stats.t_voxels, 0);
    EXPECT_EQ(direct.stats.t_voxels, 0);
    EXPECT_TRUE(staged.tolerance_reached && direct.tolerance_reached);
    EXPECT_LE(staged.lower, direct.upper);
    EXPECT_LE(direct.lower, staged.upper);
  }
}

}  // namespace clearance::test
