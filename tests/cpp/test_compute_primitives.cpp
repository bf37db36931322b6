// Every compute primitive: the OpenCL result equals the CPU backend's, and both
// match a double-precision reference written here, independently of the
// kernels (float boxes must contain the double boxes).
#include <algorithm>
#include <limits>
#include <set>

#include "compute_util.h"
#include "model/elementary_bounds.h"
#include "query/bounds/continuum.h"
#include "query/refinement/patch.h"

namespace clearance::test {

namespace {

using compute::Box;
using compute::MinMax;

// Within a few float ulps (float results of two compilers, one may contract to FMA).
bool near_float(float a, float b, int ulps = 2) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::fabs(a - b) <= ulps * std::numeric_limits<float>::epsilon() * std::max(std::fabs(a), std::fabs(b));
}

// Boxes of two backends: coordinates within a few ulps, or within 1e-12 of the
// model size near zero (where the double inputs' last bits move the float far).
int differing_boxes(const std::vector<Box>& a, const std::vector<Box>& b, double size) {
  int bad = a.size() == b.size() ? 0 : 1;
  auto same = [&](float x, float y) { return near_float(x, y) || std::fabs(double(x) - y) <= 1e-12 * size; };
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    for (int k = 0; k < 3; ++k) bad += !same(a[i].lo[k], b[i].lo[k]) || !same(a[i].hi[k], b[i].hi[k]);
  return bad;
}

// Reference K of a cell: the per-span bounds' maxima over the spans the open cell meets, eq. 4 in double.
void reference_k(const std::vector<SpanBounds>& spans, double u0, double u1, double v0, double v1, double out[4]) {
  double M[12] = {0};
  for (const SpanBounds& s : spans) {
    if (!(s.u1 > u0 && s.u0 < u1 && s.v1 > v0 && s.v0 < v1)) continue;
    const double v[12] = {s.axis_uu.x, s.axis_uu.y, s.axis_uu.z, s.axis_uv.x, s.axis_uv.y, s.axis_uv.z,
                          s.axis_vv.x, s.axis_vv.y, s.axis_vv.z, s.norm_uu,   s.norm_uv,   s.norm_vv};
    for (int q = 0; q < 12; ++q) M[q] = std::max(M[q], v[q]);
  }
  const double du = u1 - u0, dv = v1 - v0;
  for (int q = 0; q < 3; ++q) out[q] = (du * du * M[q] + 2 * du * dv * M[3 + q] + dv * dv * M[6 + q]) / 8;
  out[3] = (du * du * M[9] + 2 * du * dv * M[10] + dv * dv * M[11]) / 8;
}

// The prepared arrays of one model must agree across backends and with the references.
void check_model(const std::string& name, const Model& model, PrepareOptions options = {}) {
  SCOPED_TRACE(name);
  const auto devices = available_devices();
  std::vector<std::shared_ptr<Body>> bodies;
  for (const std::string& d : devices) bodies.push_back(prepare_on(model, d, options));
  const Body& b = *bodies[0];
  const double size = model.size > 0 ? model.size : 1.0;

  // Grid points against the evaluator of the model layer; normals are unit or zero.
  for (size_t fi = 0; fi < b.model().faces.size(); ++fi) {
    const auto& f = b.tables().faces[fi];
    for (int i = 0; i <= f.nu; ++i)
      for (int j = 0; j <= f.nv; ++j) {
        const int g = f.grid + i * (f.nv + 1) + j;
        const Vec3 ref = evaluate(b.model().faces[fi].surface, b.tables().lines[f.lines_u + i], b.tables().lines[f.lines_v + j]);
        const Vec3 got{b.grid().points[3 * g], b.grid().points[3 * g + 1], b.grid().points[3 * g + 2]};
        ASSERT_LE(norm(got - ref), 1e-12 * size) << "grid point " << g;
        const double len = std::hypot(b.grid().normals[3 * g], b.grid().normals[3 * g + 1], b.grid().normals[3 * g + 2]);
        ASSERT_TRUE(len == 0 || std::fabs(len - 1) < 1e-5);
      }
  }
  // K against the reference, rounded up; leaf boxes contain the double corner box grown by K_axis.
  for (size_t fi = 0; fi < b.model().faces.size(); ++fi) {
    const auto& f = b.tables().faces[fi];
    auto spans = second_derivative_bounds(b.model().faces[fi].surface);
    tighten_elementary_bounds(b.model().faces[fi], spans);  // as plan_grid does
    for (int i = 0; i < f.nu; ++i)
      for (int j = 0; j < f.nv; ++j) {
        const int c = f.cell + i * f.nv + j;
        double u0, u1, v0, v1, K[4];
        cell_range(b, int(fi), i, j, u0, u1, v0, v1);
        reference_k(spans, u0, u1, v0, v1, K);
        for (int q = 0; q < 4; ++q) {
          ASSERT_GE(double(b.grid().k[4 * c + q]), K[q]) << "K rounded down, cell " << c;
          ASSERT_LE(double(b.grid().k[4 * c + q]), K[q] * (1 + 1e-6) + 1e-30) << "K too loose, cell " << c;
        }
        if (b.grid().classes[c] == CELL_OUTSIDE) {
          ASSERT_TRUE(compute::box_is_empty(b.hierarchy().nodes[f.node + i * f.nv + j]));
          continue;
        }
        const Box& box = b.hierarchy().nodes[f.node + i * f.nv + j];
        for (int di = 0; di < 2; ++di)
          for (int dj = 0; dj < 2; ++dj) {
            const int g = f.grid + (i + di) * (f.nv + 1) + j + dj;
            for (int k = 0; k < 3; ++k) {
              ASSERT_LE(double(box.lo[k]), b.grid().points[3 * g + k] - K[k]);
              ASSERT_GE(double(box.hi[k]), b.grid().points[3 * g + k] + K[k]);
            }
          }
      }
  }
  // Hierarchy: each parent is exactly the union of its children; children lists skip empty nodes.
  for (const FaceGrid& g : b.hierarchy().faces)
    for (size_t L = 1; L < g.levels.size(); ++L) {
      const auto [cnu, cnv] = g.levels[L - 1];
      const auto [pnu, pnv] = g.levels[L];
      for (int i = 0; i < pnu; ++i)
        for (int j = 0; j < pnv; ++j) {
          Box u = compute::empty_box();
          std::set<int> kept;
          for (int a = 0; a < 2; ++a)
            for (int c = 0; c < 2; ++c)
              if (2 * i + a < cnu && 2 * j + c < cnv) {
                const int child = g.level_offset[L - 1] + (2 * i + a) * cnv + 2 * j + c;
                u = compute::box_union(u, b.hierarchy().nodes[child]);
                if (!compute::box_is_empty(b.hierarchy().nodes[child])) kept.insert(child);
              }
          const int parent = g.level_offset[L] + i * pnv + j;
          for (int k = 0; k < 3; ++k) ASSERT_TRUE(b.hierarchy().nodes[parent].lo[k] == u.lo[k] && b.hierarchy().nodes[parent].hi[k] == u.hi[k]);
          std::set<int> listed;
          for (int k = 0; k < 4; ++k)
            if (b.tables().children[4 * parent + k] >= 0) listed.insert(b.tables().children[4 * parent + k]);
          ASSERT_EQ(listed, kept);
        }
    }
  // Backends agree: classes and voxel lists exactly, floats within ulps, points to rounding.
  for (size_t d = 1; d < bodies.size(); ++d) {
    const Body& o = *bodies[d];
    SCOPED_TRACE(o.backend()->name());
    EXPECT_EQ(o.grid().classes, b.grid().classes);
    ASSERT_EQ(o.grid().points.size(), b.grid().points.size());
    for (size_t i = 0; i < b.grid().points.size(); ++i) ASSERT_NEAR(o.grid().points[i], b.grid().points[i], 1e-13 * size);
    ASSERT_EQ(o.grid().k.size(), b.grid().k.size());
    for (size_t i = 0; i < b.grid().k.size(); ++i) ASSERT_TRUE(near_float(o.grid().k[i], b.grid().k[i])) << i;
    EXPECT_EQ(differing_boxes(o.hierarchy().nodes, b.hierarchy().nodes, size), 0);
    EXPECT_EQ(differing_boxes(o.hierarchy().placed, b.hierarchy().placed, size), 0);
    EXPECT_EQ(o.voxels().first, b.voxels().first);
    EXPECT_EQ(o.voxels().faces, b.voxels().faces);
    // Refit after a motion, on the device-resident arrays.
    std::mt19937 rng(99);
    for (int m = 0; m < 3; ++m) {
      const compute::Motion motion = random_motion(rng, size);
      auto x = bodies[0], y = bodies[d];
      set_placement(*x, motion);
      set_placement(*y, motion);
      EXPECT_EQ(differing_boxes(x->hierarchy().placed, y->hierarchy().placed, size), 0) << "motion " << m;
    }
  }
}

std::vector<Box> random_boxes(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> c(-scale, scale), h(0, scale / 10);
  std::vector<Box> out(n);
  for (Box& b : out)
    for (int k = 0; k < 3; ++k) {
      const double m = c(rng), e = h(rng);
      b.lo[k] = float(m - e);
      b.hi[k] = float(m + e);
    }
  return out;
}

// eq. 13-20 in double, in the paper's centre form.
void reference_minmax(const Box& a, const Box& b, double& mn, double& mx) {
  double s = 0, t = 0;
  for (int k = 0; k < 3; ++k) {
    const double ca = 0.5 * (double(a.lo[k]) + a.hi[k]), ha = 0.5 * (double(a.hi[k]) - a.lo[k]);
    const double cb = 0.5 * (double(b.lo[k]) + b.hi[k]), hb = 0.5 * (double(b.hi[k]) - b.lo[k]);
    const double d = std::fabs(ca - cb);
    s += std::pow(std::max(d - ha - hb, 0.0), 2);
    t += std::pow(d + ha + hb, 2);
  }
  mn = std::sqrt(s);
  mx = std::sqrt(t);
}

}  // namespace

TEST(ComputePrimitives, PreparedArraysOnGeneratedAndBundledModels) {
  for (const auto& [name, model] : test_models(false)) check_model(name, model);
}

// Random rational faces have loose derivative bounds: cap their grids to keep the test short.
PrepareOptions small_grids() {
  PrepareOptions o;
  o.max_cells_per_face = 1024;
  return o;
}

TEST(ComputePrimitives, PreparedArraysOnRandomFaces) { check_model("random", random_model(60, 17, 5), small_grids()); }

// The element functions' fmax and fmin keep OpenCL C's meaning on the CPU backend: a NaN
// operand loses to a number (an everything box against an empty one takes inf - inf, and
// its distance must come out a number, never NaN, which every comparison would drop).
TEST(ComputePrimitives, FmaxAndFminAsOpenClDefinesThem) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(compute::fmax(nan, 1.0f), 1.0f);
  EXPECT_EQ(compute::fmax(1.0f, nan), 1.0f);
  EXPECT_EQ(compute::fmin(nan, -1.0f), -1.0f);
  EXPECT_EQ(compute::fmin(-1.0f, nan), -1.0f);
  EXPECT_TRUE(std::isnan(compute::fmax(nan, nan)));
  EXPECT_EQ(compute::fmax(2.0, 3.0), 3.0);
  EXPECT_EQ(compute::fmin(2.0, 3.0), 2.0);
  EXPECT_EQ(compute::fmax(-INFINITY, 0.0f), 0.0f);
  compute::Box everything, empty = compute::empty_box();
  for (int k = 0; k < 3; ++k) { everything.lo[k] = -INFINITY; everything.hi[k] = INFINITY; }
  const compute::MinMax m = compute::box_box_minmax(everything, empty);
  // inf - inf on every axis: the NaNs lose to 0, a lower bound whatever the boxes hold.
  EXPECT_EQ(m.min, 0.0f);
}

TEST(ComputePrimitives, BoxPairAndPointBoxDistances) {
  std::mt19937 rng(5);
  for (double scale : {1e-3, 1.0, 1e3}) {
    const auto a = random_boxes(rng, 3000, scale), b = random_boxes(rng, 3000, scale);
    std::vector<int> pairs;
    for (int i = 0; i < 20000; ++i) pairs.insert(pairs.end(), {int(rng() % a.size()), int(rng() % b.size())});
    std::vector<std::vector<MinMax>> results;
    for (const std::string& d : available_devices()) {
      std::vector<MinMax> out;
      const std::vector<int> none;
      const auto be = compute::select_backend(d);
      be->box_pairs_minmax(*be->hold_pair_tables(a, b, none, none), pairs, out);
      results.push_back(out);
    }
    for (size_t i = 0; i < pairs.size() / 2; ++i) {
      double mn, mx;
      reference_minmax(a[pairs[2 * i]], b[pairs[2 * i + 1]], mn, mx);
      for (const auto& r : results) {
        ASSERT_LE(double(r[i].min), mn) << "min above the exact value";
        ASSERT_GE(double(r[i].max), mx) << "max below the exact value";
        ASSERT_GE(double(r[i].min), mn * (1 - 1e-6) - 1e-30);
        ASSERT_LE(double(r[i].max), mx * (1 + 1e-6));
      }
      for (size_t d = 1; d < results.size(); ++d)
        ASSERT_TRUE(near_float(results[d][i].min, results[0][i].min) && near_float(results[d][i].max, results[0][i].max));
    }
    // A point as the degenerate box of its rounded coordinates.
    const Vec3 q{0.3 * scale, -0.2 * scale, 0.1 * scale};
    Box p;
    for (int k = 0; k < 3; ++k) {
      const double x = k == 0 ? q.x : k == 1 ? q.y : q.z;
      p.lo[k] = compute::round_down(x);
      p.hi[k] = compute::round_up(x);
    }
    std::vector<int> index;
    for (int i = 0; i < int(b.size()); ++i) index.push_back(i);
    std::vector<std::vector<MinMax>> pr;
    for (const std::string& d : available_devices()) {
      std::vector<MinMax> out;
      compute::select_backend(d)->point_boxes_minmax(p, b, index, out);
      pr.push_back(out);
    }
    for (size_t i = 0; i < b.size(); ++i) {
      double s = 0, t = 0;  // eq. 5-12 in double for the exact point
      const double x[3] = {q.x, q.y, q.z};
      for (int k = 0; k < 3; ++k) {
        const double c = 0.5 * (double(b[i].lo[k]) + b[i].hi[k]), h = 0.5 * (double(b[i].hi[k]) - b[i].lo[k]);
        const double dc = std::fabs(x[k] - c);
        s += std::pow(std::max(dc - h, 0.0), 2);
        t += std::pow(dc + h, 2);
      }
      for (const auto& r : pr) {
        ASSERT_LE(double(r[i].min), std::sqrt(s));
        ASSERT_GE(double(r[i].max), std::sqrt(t));
      }
      for (size_t d = 1; d < pr.size(); ++d) ASSERT_TRUE(near_float(pr[d][i].min, pr[0][i].min));
    }
  }
}

TEST(ComputePrimitives, ExpandReduceCompact) {
  const Model model = random_model(8, 3, 4);
  const auto body = prepare_on(model, "cpu", small_grids());
  const auto& ch = body->tables().children;
  // Pairs of random nodes of the same body, leaves and inner nodes alike.
  std::mt19937 rng(8);
  std::vector<int> pairs;
  for (int i = 0; i < 5000; ++i) pairs.insert(pairs.end(), {int(rng() % body->tables().nnodes), int(rng() % body->tables().nnodes)});
  std::vector<std::vector<int>> expanded;
  for (const std::string& d : available_devices()) {
    std::vector<int> out;
    const auto be = compute::select_backend(d);
    be->expand_pairs(*be->hold_pair_tables(body->hierarchy().placed, body->hierarchy().placed, ch, ch), pairs, out);
    expanded.push_back(out);
  }
  for (size_t i = 0; i < pairs.size() / 2; ++i) {
    auto kids = [&](int n) {
      std::set<int> s;
      for (int k = 0; k < 4; ++k)
        if (ch[4 * n + k] >= 0) s.insert(ch[4 * n + k]);
      if (s.empty()) s.insert(n);  // a leaf stands for itself
      return s;
    };
    std::set<std::pair<int, int>> want, got;
    for (int x : kids(pairs[2 * i]))
      for (int y : kids(pairs[2 * i + 1])) want.insert({x, y});
    for (int s = 0; s < 16; ++s) {
      const int x = expanded[0][32 * i + 2 * s], y = expanded[0][32 * i + 2 * s + 1];
      if (x >= 0) got.insert({x, y});
    }
    ASSERT_EQ(got, want);
  }
  for (size_t d = 1; d < expanded.size(); ++d) EXPECT_EQ(expanded[d], expanded[0]);

  std::vector<MinMax> mm(77777);
  std::uniform_real_distribution<float> r(0, 100);
  for (MinMax& m : mm) { m.min = r(rng); m.max = m.min + r(rng); }
  std::vector<int> ip;
  for (int i = 0; i < int(mm.size()); ++i) ip.insert(ip.end(), {i, 2 * i});
  MinMax ref{INFINITY, INFINITY};
  std::vector<int> want;
  for (size_t i = 0; i < mm.size(); ++i) {
    ref.min = std::min(ref.min, mm[i].min);
    ref.max = std::min(ref.max, mm[i].max);
    if (mm[i].min <= 3.5f) want.insert(want.end(), {ip[2 * i], ip[2 * i + 1]});
  }
  for (const std::string& d : available_devices()) {
    auto be = compute::select_backend(d);
    const MinMax got = be->min_reduce(mm);
    EXPECT_EQ(got.min, ref.min) << d;
    EXPECT_EQ(got.max, ref.max) << d;
    std::vector<int> out;
    be->compact_below(mm, ip, 3.5f, out);
    EXPECT_EQ(out, want) << d;
  }
}

}  // namespace clearance::test

namespace clearance::test {

namespace {

// A point of triangle t at barycentric (u, v).
Vec3 on_triangle(const Vec3* t, double u, double v) { return t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]); }

// Points on a patch's surface: here the patch is its triangles, or its pieces (K is an
// over-estimate, which any bound may take).
std::vector<Vec3> samples(const Patch& p, int n) {
  std::vector<Vec3> out;
  auto fill = [&](const Vec3* t) {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) out.push_back(on_triangle(t, double(i) / n, double(j) / n));
  };
  if (p.clip) {
    p.clip->each_triangle(fill);
  } else {
    const Vec3 t[2][3] = {{p.corner[0], p.corner[1], p.corner[3]}, {p.corner[0], p.corner[3], p.corner[2]}};
    for (const auto& x : t) fill(x);
  }
  return out;
}

}  // namespace

// The refinement's bound of patch pairs (kernels/shared/patch_bound.h): the same on both
// backends, at or below the sampled distance of the two patches' surfaces (flat quads,
// some clipped to a piece inside one triangle, side b's on a plane that its face names),
// and not far below it where K is 0.
TEST(ComputePrimitives, PatchPairBounds) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  const double c = std::cos(0.7), s = std::sin(0.7);
  const compute::Motion ra{c, -s, 0, s, c, 0, 0, 0, 1, 0, 0, 0}, rb{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  auto make = [&](bool on_plane, const compute::Motion* frame) {
    Patch p;
    const Vec3 o{3 * u(rng), 3 * u(rng), on_plane ? 0.0 : 1 + 2 * unit(rng)};
    for (Vec3& x : p.corner) x = o + Vec3{0.6 * u(rng), 0.6 * u(rng), on_plane ? 0.0 : 0.3 * u(rng)};
    p.k = rng() % 3 == 0 ? 0.0 : 0.05 * unit(rng);
    p.k_axis = {p.k, p.k, p.k};
    p.frame = frame;
    p.face = on_plane ? 0 : -1;
    p.inside = rng() % 2 == 0;
    if (!p.inside) {  // a piece inside the first triangle, at a few of its points
      auto clip = std::make_shared<TrimClip>();
      const Vec3 t[3] = {p.corner[0], p.corner[1], p.corner[3]};
      const int n = 1 + int(rng() % 3);
      for (int k = 0; k < n; ++k) {
        double a = unit(rng), b = unit(rng);
        if (a + b > 1) { a = 1 - a; b = 1 - b; }
        clip->points.push_back(on_triangle(t, a, b));
      }
      clip->ends = {n};
      p.clip = clip;
    }
    return p;
  };
  std::vector<Patch> pa, pb;
  compute::PatchSet sa, sb;
  for (int i = 0; i < 40; ++i) {
    pa.push_back(make(false, &ra));
    append_record(pa.back(), sa);
    pb.push_back(make(true, &rb));
    append_record(pb.back(), sb);
  }
  Analytic plane;  // side b's face 0: the plane z = 0, on which its patches lie
  plane.kind = Analytic::Kind::plane;
  plane.axis = {0, 0, 1};
  sb.surfaces = {surface_record(plane, rb)};
  std::vector<int> pairs;
  std::vector<double> floors;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      pairs.insert(pairs.end(), {i, j});
      floors.push_back((i + j) % 17 == 0 ? 100.0 : 0.0);  // a floor that settles the pair stands
    }
  compute::PatchPairArgs args{};
  for (int k = 0; k < 9; ++k) { args.frame_a[k] = ra[k]; args.frame_b[k] = rb[k]; }
  args.margin = 1e-12;
  args.cutoff = args.settles = INFINITY;
  args.surfaces = 1;
  std::vector<std::vector<double>> results;
  for (const std::string& d : available_devices()) {
    const auto be = compute::select_backend(d);
    std::vector<double> out;
    be->patch_pair_bounds(*be->hold_patches(sa, sb), pairs, floors, args, out);
    results.push_back(out);
  }
  std::vector<double> without;  // the patches' bound alone, without the plane's floor
  args.surfaces = 0;
  const auto cpu = compute::select_backend("cpu");
  cpu->patch_pair_bounds(*cpu->hold_patches(sa, sb), pairs, floors, args, without);
  int tight = 0, floored = 0;
  for (size_t n = 0; n < floors.size(); ++n) {
    const Patch &x = pa[pairs[2 * n]], &y = pb[pairs[2 * n + 1]];
    const double got = results[0][n];
    for (size_t d = 1; d < results.size(); ++d) ASSERT_NEAR(results[d][n], got, 1e-12 * (1 + got)) << n;
    if (floors[n] > 0) {
      ASSERT_EQ(got, floors[n]);
      continue;
    }
    double sampled = INFINITY;
    for (const Vec3& p : samples(x, 16))
      for (const Vec3& q : samples(y, 16)) sampled = std::min(sampled, norm(p - q));
    ASSERT_LE(got, sampled + 1e-12) << n;
    ASSERT_GE(got, without[n]) << n;
    floored += got > without[n];
    if (x.k == 0 && y.k == 0) {
      ASSERT_GE(got, sampled - 0.15) << n;  // the samples' spacing
      ++tight;
    }
  }
  EXPECT_GT(tight, 50);
  EXPECT_GT(floored, 10);
}

}  // namespace clearance::test
