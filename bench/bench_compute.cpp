// Compute-layer benchmark: preparation time per stage for the models in
// tests/data and ../shared/models, refit time, box-pair min/max throughput on
// each backend against the measured arithmetic peak, and the refinement's
// patch-pair bound throughput on each backend.
// Also how tight the deviation bound K is: K over the deviation sampled in each
// cell, per surface type.
// Usage: clearance_bench [--repeats N] [--models-only | --pairs-only | --tightness-only]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "compute/select.h"
#include "prepare/body.h"
#include "query/refinement/patch.h"

namespace clearance::bench {
double measure_peak_flops();
}

using namespace clearance;
namespace fs = std::filesystem;

namespace {

// Operations of one box pair in box_box_minmax: per axis 4 subtractions, 4
// max, 2 multiply-adds (counted 2 each); then 2 sqrt and 2 scalings.
constexpr double kFlopsPerPair = 3 * (4 + 4 + 4) + 2 + 2;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::vector<std::string> model_files() {
  std::vector<std::string> out;
  for (const char* dir : {CLEARANCE_SHARED_MODELS, CLEARANCE_TEST_DATA}) {
    if (!fs::is_directory(dir)) continue;
    std::vector<std::string> here;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep") here.push_back(e.path().string());
    }
    std::sort(here.begin(), here.end());
    out.insert(out.end(), here.begin(), here.end());
    if (!out.empty()) break;  // the shared models include the bundled ones
  }
  return out;
}

std::vector<std::string> devices() {
  std::vector<std::string> out{"cpu"};
  try {
    compute::select_backend("opencl");
    out.push_back("opencl");
  } catch (const std::exception& e) {
    std::printf("(no OpenCL device: %s)\n", e.what());
  }
  return out;
}

void bench_models(int repeats) {
  std::printf("\nPreparation, median of %d (seconds per stage; refit = one placement change, warm)\n", repeats);
  std::printf("%-34s %-7s %6s %8s %7s %7s %7s %7s %7s %7s %7s %8s %7s\n", "model", "device", "faces", "cells", "plan", "grid",
              "trims", "leaves", "hier", "voxels", "total", "refit", "MiB");
  for (const std::string& path : model_files()) {
    const Model model = brep::model_from_shape(brep::read_shape_file(path));
    const std::string name = fs::path(path).parent_path().filename().string() + "/" + fs::path(path).filename().string();
    for (const std::string& d : devices()) {
      std::vector<double> plan, grid, cls, leaves, hier, vox, total, refit;
      BodySummary s;
      for (int r = 0; r < repeats; ++r) {
        PrepareOptions o;
        o.device = d;
        auto body = prepare(model, o);
        s = body->summary();
        plan.push_back(s.times.plan); grid.push_back(s.times.grid); cls.push_back(s.times.classify);
        leaves.push_back(s.times.leaves); hier.push_back(s.times.hierarchy); vox.push_back(s.times.voxels);
        total.push_back(s.times.total);
        compute::Motion m{0, -1, 0, 1, 0, 0, 0, 0, 1, 10, 20, 30};
        set_placement(*body, m);  // warm the refit kernels
        m[9] = 11;                // a placement that differs: an unchanged one is not refit
        const double t0 = now();
        set_placement(*body, m);
        refit.push_back(now() - t0);
      }
      std::printf("%-34s %-7s %6d %8d %7.4f %7.4f %7.4f %7.4f %7.4f %7.4f %7.4f %8.5f %7.1f\n", name.c_str(), d.c_str(),
                  s.faces, s.cells, median(plan), median(grid), median(cls), median(leaves), median(hier), median(vox),
                  median(total), median(refit), s.memory_bytes / 1048576.0);
    }
  }
}

// K over the sampled deviation |S - L| (7 x 7 points per cell, L the cell's two
// triangles), per cell whose deviation is not at rounding level, grouped by the
// original surface type: the median and the 90th percentile over all models.
void bench_tightness() {
  std::map<std::string, std::vector<double>> ratios;
  for (const std::string& path : model_files()) {
    const auto body = prepare(brep::model_from_shape(brep::read_shape_file(path)), PrepareOptions{});
    const auto& t = body->tables();
    for (size_t fi = 0; fi < t.faces.size(); ++fi) {
      const auto& f = t.faces[fi];
      const Face& face = body->model().faces[fi];
      const int cells = f.nu * f.nv, step = std::max(1, cells / 200);  // at most about 200 cells a face
      for (int c = 0; c < cells; c += step) {
        const int i = c / f.nv, j = c % f.nv;
        if (body->grid().classes[f.cell + c] == CELL_OUTSIDE) continue;
        const double u0 = t.lines[f.lines_u + i], u1 = t.lines[f.lines_u + i + 1];
        const double v0 = t.lines[f.lines_v + j], v1 = t.lines[f.lines_v + j + 1];
        auto grid = [&](int a, int b) {
          const double* q = body->grid().points.data() + 3 * (f.grid + (i + a) * (f.nv + 1) + j + b);
          return Vec3{q[0], q[1], q[2]};
        };
        const Vec3 p00 = grid(0, 0), p10 = grid(1, 0), p01 = grid(0, 1), p11 = grid(1, 1);
        double dev = 0;
        for (int x = 0; x <= 6; ++x)
          for (int y = 0; y <= 6; ++y) {
            const double a = x / 6.0, b = y / 6.0;
            const Vec3 l = a >= b ? p00 + a * (p10 - p00) + b * (p11 - p10) : p00 + b * (p01 - p00) + a * (p11 - p01);
            dev = std::max(dev, norm(evaluate(face.surface, u0 + a * (u1 - u0), v0 + b * (v1 - v0)) - l));
          }
        const double k = body->grid().k[4 * (f.cell + c) + 3];
        if (dev > 1e-12 * body->model().size) ratios[face.surface_type].push_back(k / dev);
      }
    }
  }
  std::printf("\nDeviation bound K over the sampled deviation, per cell (all models; 1 = exact)\n");
  std::printf("%-22s %9s %9s %9s\n", "surface", "cells", "median", "90%");
  for (auto& [type, r] : ratios) {
    std::sort(r.begin(), r.end());
    std::printf("%-22s %9zu %9.2f %9.2f\n", type.c_str(), r.size(), r[r.size() / 2], r[r.size() * 9 / 10]);
  }
}

void bench_pairs(int repeats) {
  const double peak = bench::measure_peak_flops();
  std::printf("\nArithmetic peak (measured, FMA loop, all threads, float): %.1f GFLOP/s\n", peak / 1e9);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> c(-100, 100), h(0, 5);
  const int nboxes = 1 << 16, npairs = 1 << 22;
  std::vector<compute::Box> a(nboxes), b(nboxes);
  for (auto* v : {&a, &b})
    for (auto& x : *v)
      for (int k = 0; k < 3; ++k) {
        const float m = c(rng), e = h(rng);
        x.lo[k] = m - e;
        x.hi[k] = m + e;
      }
  std::vector<int> pairs(2 * size_t(npairs));
  for (auto& p : pairs) p = int(rng() % nboxes);
  std::printf("Box-pair min/max (eq. 13-20), %d pairs per call, median of %d calls, boxes held, pairs in and answers out\n", npairs, repeats);
  std::printf("%-70s %14s %10s %9s\n", "device", "pairs/s", "GFLOP/s", "of peak");
  for (const std::string& d : devices()) {
    auto be = compute::select_backend(d);
    std::vector<compute::MinMax> out;
    const std::vector<int> none;
    const auto held = be->hold_pair_tables(a, b, none, none);  // the boxes stay on the device, as in a traversal
    be->box_pairs_minmax(*held, pairs, out);  // warm
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = now();
      be->box_pairs_minmax(*held, pairs, out);
      t.push_back(now() - t0);
    }
    const double rate = npairs / median(t);
    std::printf("%-70s %14.3e %10.2f %8.1f%%\n", be->name().c_str(), rate, rate * kFlopsPerPair / 1e9,
                100 * rate * kFlopsPerPair / peak);
  }
}

// The refinement's bound of patch pairs (kernels/shared/patch_bound.h) as a round hands
// them over: flat quads of 0.5 in a 6-wide square on each side, the sides 1 apart, half
// of them boundary patches with a trim piece, pairs drawn at random, the cutoff at 2
// (about half the pairs go on their boxes or axes, the rest reach the hulls and pieces).
void bench_patch_pairs(int repeats) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  const int npatches = 4096, npairs = 1 << 18;
  static const compute::Motion identity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  compute::PatchSet sets[2];
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < npatches; ++i) {
      Patch p;
      const Vec3 o{3 * u(rng), 3 * u(rng), 1.0 * side + 0.2 * u(rng)};
      for (Vec3& x : p.corner) x = o + Vec3{0.5 * u(rng), 0.5 * u(rng), 0.05 * u(rng)};
      p.k = 0.01;
      p.k_axis = {0.01, 0.01, 0.01};
      p.frame = &identity;
      p.face = 0;
      p.inside = i % 2 == 0;
      if (!p.inside) {
        auto clip = std::make_shared<TrimClip>();
        // The first triangle (c0, c1, c3) less its corner at c3: convex, in order.
        clip->points = {p.corner[0], p.corner[1], 0.5 * (p.corner[1] + p.corner[3]), 0.5 * (p.corner[0] + p.corner[3])};
        clip->ends = {4};
        p.clip = clip;
      }
      append_record(p, sets[side]);
    }
  std::vector<int> pairs(2 * size_t(npairs));
  for (auto& p : pairs) p = int(rng() % npatches);
  const std::vector<double> floors(npairs, 0.0);
  compute::PatchPairArgs args{};
  for (int k = 0; k < 9; ++k) args.frame_a[k] = args.frame_b[k] = identity[k];
  args.margin = 1e-12;
  args.cutoff = 2.0;
  args.settles = 1.9;
  std::printf("\nPatch-pair bound (the refinement's, sec. 5.3), %d pairs per call, median of %d calls, patches held\n",
              npairs, repeats);
  std::printf("%-70s %14s %10s\n", "device", "pairs/s", "kept");
  for (const std::string& d : devices()) {
    auto be = compute::select_backend(d);
    const auto held = be->hold_patches(sets[0], sets[1]);
    std::vector<double> out;
    be->patch_pair_bounds(*held, pairs, floors, args, out);  // warm, and the patches sent
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = now();
      be->patch_pair_bounds(*held, pairs, floors, args, out);
      t.push_back(now() - t0);
    }
    const long kept = std::count_if(out.begin(), out.end(), [&](double x) { return x <= args.cutoff; });
    std::printf("%-70s %14.3e %9.1f%%\n", be->name().c_str(), npairs / median(t), 100.0 * kept / npairs);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  bool models = true, pairs = true, tightness = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--models-only")) pairs = tightness = false;
    else if (!std::strcmp(argv[i], "--pairs-only")) models = tightness = false;
    else if (!std::strcmp(argv[i], "--tightness-only")) models = pairs = false;
    else {
      std::fprintf(stderr, "usage: clearance_bench [--repeats N] [--models-only | --pairs-only | --tightness-only]\n");
      return 2;
    }
  }
  try {
    if (pairs) {
      bench_pairs(repeats);
      bench_patch_pairs(repeats);
    }
    if (models) bench_models(repeats);
    if (tightness) bench_tightness();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clearance_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
