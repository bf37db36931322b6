// Enclosure, zero violations: dense samples of the exact surface (25 per cell)
// lie inside their cell's leaf box and within K_dist of the cell's two
// triangles, and, those inside the trims, inside the refit box after random rigid
// motions, and inside the moved box after small turns off them (a boundary cell's
// refit box holds its pieces inside the trims, not the whole cell); every sample lies in its cell's disc (prepare/leaf_disc.h), whose gap to a
// random point after two of the motions is no more than the moved sample's distance to it; every
// sample lies in an occupied voxel that lists its face. Over the
// generated and bundled models, 1000 random NURBS faces, and ../shared/models when present.
#include "clearance/trims.h"
#include "compute_util.h"
#include "query/side.h"

namespace clearance::test {

namespace {

struct Counts {
  long samples = 0, box = 0, triangle = 0, voxel = 0, moved = 0, disc = 0, disc_gap = 0;
  long trimmed_away = 0;  // moved samples outside the trims that their refit box leaves out
};

constexpr double kLocal[5] = {0.0, 0.23, 0.5, 0.77, 1.0};

// The motion turned by `angle` about a fixed slanted axis, then shifted by `shift`.
compute::Motion nudged(const compute::Motion& m, double angle, double shift) {
  const compute::Motion R = turn(unit(Vec3{1, 2, 3}), angle, {0, 0, 0});
  compute::Motion out{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) out[3 * i + j] += R[3 * i + k] * m[3 * k + j];
    out[9 + i] = m[9 + i] + shift * (i + 1) / 3.0;
  }
  return out;
}

Counts check_body(Body& body, int motions, unsigned seed) {
  Counts n;
  const auto& t = body.tables();
  const double slack = 1e-12 * (body.model().size > 0 ? body.model().size : 1.0);
  std::vector<Vec3> samples;
  std::vector<int> sample_node;
  std::vector<char> sample_on_face;
  auto grid = [&](const compute::FaceTable& f, int i, int j) {
    const double* q = body.grid().points.data() + 3 * (f.grid + i * (f.nv + 1) + j);
    return Vec3{q[0], q[1], q[2]};
  };
  for (size_t fi = 0; fi < t.faces.size(); ++fi) {
    const auto& f = t.faces[fi];
    const NurbsSurface& s = body.model().faces[fi].surface;
    for (int i = 0; i < f.nu; ++i)
      for (int j = 0; j < f.nv; ++j) {
        const int c = f.cell + i * f.nv + j, node = f.node + i * f.nv + j;
        if (body.grid().classes[c] == CELL_OUTSIDE) continue;
        double u0, u1, v0, v1;
        cell_range(body, int(fi), i, j, u0, u1, v0, v1);
        const Vec3 p00 = grid(f, i, j), p10 = grid(f, i + 1, j), p01 = grid(f, i, j + 1), p11 = grid(f, i + 1, j + 1);
        for (double a : kLocal)
          for (double b : kLocal) {
            const Vec3 p = evaluate(s, u0 + a * (u1 - u0), v0 + b * (v1 - v0));
            ++n.samples;
            if (!contains(body.hierarchy().nodes[node], p)) ++n.box;
            if (norm(p - interpolant(p00, p10, p01, p11, a, b)) > body.grid().k[4 * c + 3] + slack) ++n.triangle;
            {
              const CellDisc& d = body.hierarchy().discs[c];
              const Vec3 x = p - Vec3{d.m[0], d.m[1], d.m[2]}, nd = unit_normal(d);
              const double along = dot(nd, x);
              if (!(std::fabs(along) <= d.h && norm(x - along * nd) <= d.r)) ++n.disc;
            }
            // The voxel of the point, with the same slack the occupancy used.
            const auto& g = body.voxels().grid;
            bool listed = false;
            int v[3];
            const double x[3] = {p.x, p.y, p.z};
            // The grid spans the union of the leaf boxes; a point on its far face maps to index dims.
            for (int k = 0; k < 3; ++k) v[k] = std::min(g.dims[k] - 1, int(std::floor((x[k] - g.origin[k]) / g.size[k])));
            if (v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < g.dims[0] && v[1] < g.dims[1] && v[2] < g.dims[2]) {
              const int id = (v[0] * g.dims[1] + v[1]) * g.dims[2] + v[2];
              for (int q = body.voxels().first[id]; q < body.voxels().first[id + 1]; ++q) listed |= body.voxels().faces[q] == int(fi);
            }
            if (!listed) ++n.voxel;
            samples.push_back(p);
            sample_node.push_back(node);
            sample_on_face.push_back(body.grid().classes[c] == CELL_INSIDE ||
                                     inside_trims(body.model().faces[fi], {u0 + a * (u1 - u0), v0 + b * (v1 - v0)}));
          }
      }
  }
  std::mt19937 rng(seed);
  compute::Motion refit{};
  for (int m = 0; m < 3 * motions; ++m) {
    // A random motion (refit), then two turns of 0.004 and 0.009 and a shift off it (the
    // refit's boxes moved, prepare/moved_boxes.h).
    const compute::Motion motion = m % 3 == 0 ? (refit = random_motion(rng, 2 * body.model().size))
                                              : nudged(refit, m % 3 == 1 ? 0.004 : 0.009, 0.1 * body.model().size);
    set_placement(body, motion);
    const BodySide side(body);
    std::uniform_real_distribution<double> reach(-2 * body.model().size, 2 * body.model().size);
    for (size_t i = 0; i < samples.size(); ++i) {
      const Vec3 x = moved(motion, samples[i]);
      if (!contains(body.hierarchy().placed[sample_node[i]], x)) ++(sample_on_face[i] ? n.moved : n.trimmed_away);
      // A point near the body, and one a hair off the sample: the gap bounds both from below
      // (over the first motions: the sample's disc is the same in all of them).
      if (m >= 2) continue;
      const Vec3 far = x + Vec3{reach(rng), reach(rng), reach(rng)}, near = x + 1e-3 * Vec3{reach(rng), reach(rng), reach(rng)};
      const PlacedDisc leaf = side.leaf_disc(sample_node[i]);
      for (const Vec3& q : {far, near})
        if (disc_gap(leaf, {q, {1, 0, 0}, 0, 0, nullptr}) - slack > norm(x - q)) ++n.disc_gap;
    }
  }
  return n;
}

void expect_no_violations(const std::string& name, const Counts& n) {
  EXPECT_GT(n.samples, 0) << name;
  EXPECT_EQ(n.box, 0) << name << ": samples outside their leaf box";
  EXPECT_EQ(n.triangle, 0) << name << ": samples farther than K_dist from their cell's triangles";
  EXPECT_EQ(n.voxel, 0) << name << ": samples in a voxel that does not list their face";
  EXPECT_EQ(n.moved, 0) << name << ": moved samples outside their refit (or moved) box";
  EXPECT_EQ(n.disc, 0) << name << ": samples outside their cell's disc";
  EXPECT_EQ(n.disc_gap, 0) << name << ": disc gaps above a moved sample's distance";
}

}  // namespace

TEST(Enclosure, GeneratedAndBundledModels) {
  long total = 0, trimmed_away = 0;
  for (const auto& [name, model] : test_models(false)) {
    for (const std::string& device : available_devices()) {
      auto body = prepare_on(model, device);
      const Counts n = check_body(*body, 20, 1);
      expect_no_violations(name + " on " + device, n);
      total += n.samples;
      trimmed_away += n.trimmed_away;
    }
  }
  // The boundary cells' refit boxes are their pieces', tighter than the cells'.
  EXPECT_GT(trimmed_away, 0);
  std::printf("  %ld samples, 20 motions each; %ld outside the trims left out of the refit boxes\n", total, trimmed_away);
}

TEST(Enclosure, ThousandRandomFaces) {
  PrepareOptions o;
  o.max_cells_per_face = 64;
  o.min_cells = 2;
  for (const std::string& device : available_devices()) {
    auto body = prepare_on(random_model(1000, 2026), device, o);
    ASSERT_EQ(body->model().faces.size(), 1000u);
    const Counts n = check_body(*body, 20, 2);
    expect_no_violations("random faces on " + device, n);
    std::printf("  %s: %ld samples over %d cells, 20 motions\n", device.c_str(), n.samples, body->tables().ncells);
  }
}

// Needs ../shared/models beside the checkout; skipped without it.
TEST(Enclosure, SharedModels) {
  const auto files = shared_model_files();
  if (files.empty()) GTEST_SKIP() << "../shared/models not present";
  for (const std::string& path : files) {
    auto body = prepare_on(brep::model_from_shape(brep::read_shape_file(path)), "cpu");
    const Counts n = check_body(*body, 20, 3);
    expect_no_violations(path, n);
    std::printf("  %-60s %8ld samples, %6d cells\n", path.substr(path.find("models/") + 7).c_str(), n.samples,
                body->tables().ncells);
  }
}

}  // namespace clearance::test
