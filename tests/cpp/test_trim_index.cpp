// The trim index answers as the plain scans over every segment do: the same side of
// the trims for every point (inside_trims, on_face), the nearest segment, and each
// segment near a box exactly once. Faces of the generated shapes and the bundled models, and loops
// made to stress the grid: thousands of segments, a flat loop, shared vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "clearance/trims.h"
#include "models.h"
#include "trims/trim_index.h"

namespace clearance::test {

namespace {

struct Tally {
  long points = 0, boxes = 0, near = 0;
};

// Points over the loops' box grown by a tenth, the loops' own vertices and the
// midpoints of their segments (on the boundary, where the half-open rule decides),
// and boxes from a point to a tenth of the loops' size.
void check_face(const Face& face, std::mt19937& rng, Tally& tally, const std::string& what) {
  const std::vector<TrimSegment> segs = trim_segments(face);
  const TrimIndex index(segs);
  double lo_s = INFINITY, hi_s = -INFINITY, lo_t = INFINITY, hi_t = -INFINITY;
  for (const TrimSegment& g : segs) {
    lo_s = std::min({lo_s, g.a.x, g.b.x});
    hi_s = std::max({hi_s, g.a.x, g.b.x});
    lo_t = std::min({lo_t, g.a.y, g.b.y});
    hi_t = std::max({hi_t, g.a.y, g.b.y});
  }
  const double ws = hi_s - lo_s, wt = hi_t - lo_t;
  std::uniform_real_distribution<double> u(-0.1, 1.1), size(0.0, 0.1);
  std::vector<Vec2> probes;
  for (int k = 0; k < 300; ++k) probes.push_back({lo_s + u(rng) * ws, lo_t + u(rng) * wt});
  for (const TrimSegment& g : segs) probes.insert(probes.end(), {g.a, {0.5 * (g.a.x + g.b.x), 0.5 * (g.a.y + g.b.y)}});
  auto to_segment = [](Vec2 p, const TrimSegment& g) {
    const double lx = g.b.x - g.a.x, ly = g.b.y - g.a.y, len2 = lx * lx + ly * ly;
    const double f = len2 > 0 ? std::clamp(((p.x - g.a.x) * lx + (p.y - g.a.y) * ly) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - g.a.x - f * lx, p.y - g.a.y - f * ly);
  };
  for (const Vec2& p : probes) {
    ++tally.points;
    ASSERT_EQ(index.inside(p), inside_trims(face, p)) << what << " at (" << p.x << ", " << p.y << ")";
    ASSERT_EQ(on_face(face, index, p), on_face(face, p)) << what << " at (" << p.x << ", " << p.y << ")";
    // The nearest segment: as near as the nearest of a scan over all.
    double scan = INFINITY;
    for (const TrimSegment& g : segs) scan = std::min(scan, to_segment(p, g));
    const int k = index.nearest(p);
    ASSERT_GE(k, 0) << what;
    ASSERT_EQ(to_segment(p, segs[size_t(k)]), scan) << what << " at (" << p.x << ", " << p.y << ")";
  }
  for (int k = 0; k < 100; ++k) {
    const double s = lo_s + u(rng) * ws, t = lo_t + u(rng) * wt, hs = size(rng) * ws, ht = size(rng) * wt;
    std::vector<int> seen(segs.size(), 0), expected(segs.size(), 0);
    index.each_near(s, s + hs, t, t + ht, [&](const TrimSegment& g) { ++seen[&g - index.segments().data()]; });
    for (size_t n = 0; n < segs.size(); ++n) {
      const TrimSegment& g = segs[n];
      expected[n] = std::max(g.a.x, g.b.x) >= s - g.deviation && std::min(g.a.x, g.b.x) <= s + hs + g.deviation &&
                    std::max(g.a.y, g.b.y) >= t - g.deviation && std::min(g.a.y, g.b.y) <= t + ht + g.deviation;
      tally.near += expected[n];
    }
    ++tally.boxes;
    ASSERT_EQ(seen, expected) << what << ": box at (" << s << ", " << t << ")";
  }
}

Face face_of_loops(std::vector<TrimLoop> loops) {
  Face f;
  f.surface.degree_u = f.surface.degree_v = 1;
  f.surface.count_u = f.surface.count_v = 2;
  f.surface.knots_u = f.surface.knots_v = {0, 0, 1, 1};
  f.surface.poles = {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}};
  f.loops = std::move(loops);
  return f;
}

}  // namespace

TEST(TrimIndex, AgreesWithTheScansOnModels) {
  std::mt19937 rng(7);
  Tally tally;
  int faces = 0;
  auto check_model = [&](const std::string& name, const Model& m) {
    for (const Face& f : m.faces) {
      if (f.loops.empty()) continue;
      ++faces;
      check_face(f, rng, tally, name + " " + element_name(f));
      if (testing::Test::HasFatalFailure()) return;
    }
  };
  for (const NamedShape& s : generated_shapes()) check_model(s.name, brep::model_from_shape(s.shape));
  for (const std::string& path : bundled_model_files()) check_model(path, brep::model_from_shape(brep::read_shape_file(path)));
  EXPECT_GT(faces, 50);
  EXPECT_GT(tally.near, 1000);  // the boxes met segments, not only empty space
  std::printf("%d faces, %ld points, %ld boxes meeting %ld segments\n", faces, tally.points, tally.boxes, tally.near);
}

TEST(TrimIndex, StressedGrids) {
  std::mt19937 rng(11);
  Tally tally;
  // A circle of 5000 segments with a square hole: many cells, crossings in every row.
  TrimLoop circle, hole;
  for (int k = 0; k < 5000; ++k) {
    const double a = 2 * M_PI * k / 5000;
    circle.points.push_back({0.5 + 0.4 * std::cos(a), 0.5 + 0.4 * std::sin(a)});
  }
  circle.deviation = 1e-5;
  hole.points = {{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}};
  hole.exact = {1, 1, 1, 1};
  check_face(face_of_loops({circle, hole}), rng, tally, "circle with a hole");
  // A zigzag whose vertices sit on a few rows of t: rays through shared vertices.
  TrimLoop zig;
  for (int k = 0; k <= 200; ++k) zig.points.push_back({k / 200.0, k % 2 ? 0.75 : 0.25});
  zig.points.push_back({1.0, 0.0});
  zig.points.push_back({0.0, 0.0});
  check_face(face_of_loops({zig}), rng, tally, "zigzag");
  // A loop flat in t (no area): every point outside, and boxes on its line.
  TrimLoop flat;
  flat.points = {{0.0, 0.5}, {0.3, 0.5}, {1.0, 0.5}};
  check_face(face_of_loops({flat}), rng, tally, "flat loop");
  EXPECT_GT(tally.near, 1000);
}

}  // namespace clearance::test
