// Query benchmark: ours (CPU backend and OpenCL) side by side with OCCT's
// BRepExtrema_DistShapeShape (one thread and SetMultiThread) and FCL (OBBRSS
// BVHs on tessellations at two deflections), in one run on one machine, on the
// paper's surfaces (Table 1, Table 3, the Fig. 16 sweep), real solid pairs in
// random placements (Table 5) and a moving-part sequence. Writes JSON for
// bench/report.py, which draws the plots and writes the report.
// Usage: clearance_query_bench --json OUT.json [--quick] [--only TEXT] [--ours] [--unseen] [--repeats N] [--device-levels]
//   --only TEXT  the cases whose name contains TEXT; --ours  our methods only (profiling);
//   --repeats N  warm queries per placement, for every case (profiling: the queries then
//                outweigh the preparation in perf's samples);
//   --device-levels  every traversal level and refinement round of the OpenCL runs on the device
//                (DistanceRequest::device_min_pairs = 0), where by default only levels
//                of 65536 pairs or more go there: the device path's own cost
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <Geom_Surface.hxx>
#include <gp_Ax1.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "clearance/distance.h"
#include "fits.h"
#include "paper_surfaces.h"
#include "prepare/body.h"

namespace clearance::bench {
double measure_peak_flops();
}

using namespace clearance;
namespace fs = std::filesystem;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double shape_size(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::Add(s, b, false);
  return std::sqrt(b.SquareExtent());
}

compute::Motion motion_of(const gp_Trsf& t) {
  compute::Motion m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[3 * r + c] = t.Value(r + 1, c + 1);
    m[9 + r] = t.Value(r + 1, 4);
  }
  return m;
}

// One method's figures at one placement.
struct Sample {
  double value = NAN, lower = NAN, upper = NAN;  // value: what the method reports as the distance
  double warm = NAN, warm_min = NAN, warm_max = NAN;
  bool verified = false;   // value is the distance of two points on the exact surfaces
  bool reached = true;     // our tolerance met
  std::string stop;
  std::map<std::string, double> stages;
  std::map<std::string, double> counters;  // ours: leaf pairs, pairs bounded, refinement rounds
  std::vector<long> levels;
};

struct MethodRun {
  std::string method, device;
  double cold = NAN;        // set-up + first query
  double setup = NAN;       // preparation / meshing + BVH build alone
  double memory_mb = NAN;
  long triangles = 0;
  std::vector<Sample> samples;  // one per placement (missing: NaN)
};

struct Case {
  std::string name, kind;
  TopoDS_Shape a, b;
  std::vector<gp_Trsf> placements;
  int brep_every = 1;       // BRepExtrema at every n-th placement only (it takes seconds)
  int repeats = 3;
};

// --- ours ---------------------------------------------------------------------
bool g_device_levels = false;  // --device-levels

MethodRun run_ours(const Case& c, const std::string& device, double rel_tol, const std::string& suffix = "") {
  MethodRun out;
  out.method = (device == "cpu" ? "ours-cpu" : "ours-opencl") + suffix;
  const double t0 = now();
  PrepareOptions o;
  o.device = device;
  auto A = prepare(brep::model_from_shape(c.a), o);
  auto B = prepare(brep::model_from_shape(c.b), o);
  out.setup = now() - t0;
  out.device = A->summary().device;
  out.memory_mb = double(A->summary().memory_bytes + B->summary().memory_bytes) / 1048576.0;
  DistanceRequest req;
  req.relative_tolerance = rel_tol;
  if (g_device_levels && device != "cpu") req.device_min_pairs = 0;
  DistanceResult r;
  for (size_t i = 0; i < c.placements.size(); ++i) {
    Sample s;
    std::vector<double> t;
    // A moving part starts each update from the last one's witnesses, as the live
    // Clearance object does: Newton there finds a near upper bound before the traversal.
    if (c.kind == "moving" && i > 0) {
      req.seed_face_a = r.w1.face, req.seed_st_a = r.w1.st;
      req.seed_face_b = r.w2.face, req.seed_st_b = r.w2.st;
    }
    for (int k = 0; k < (i == 0 ? c.repeats + 1 : c.repeats); ++k) {
      const double q0 = now();
      set_placement(*B, motion_of(c.placements[i]));
      r = distance(*A, *B, req);
      const double dt = now() - q0;
      if (i == 0 && k == 0) out.cold = out.setup + dt;
      else t.push_back(dt);
    }
    s.value = r.upper; s.lower = r.lower; s.upper = r.upper; s.verified = true;
    s.reached = r.tolerance_reached; s.stop = r.stop_reason();
    s.warm = median(t); s.warm_min = *std::min_element(t.begin(), t.end()); s.warm_max = *std::max_element(t.begin(), t.end());
    s.stages = {{"voxels", r.stats.t_voxels}, {"traverse", r.stats.t_traverse}, {"refine", r.stats.t_refine},
                {"polish", r.stats.t_polish}, {"total", r.stats.t_total}};
    s.levels = r.stats.pairs_per_level;
    s.counters = {{"broadphase_pairs", double(r.stats.broadphase_pairs)}, {"leaf_pairs", double(r.stats.leaf_pairs)}, {"pairs_bounded", double(r.stats.pairs_bounded)},
                  {"refinements", double(r.stats.refinements)}, {"polishes", double(r.stats.polishes)},
                  {"polish_gains", double(r.stats.polish_gains)}};
    out.samples.push_back(s);
  }
  return out;
}

// --- BRepExtrema ----------------------------------------------------------------
MethodRun run_brep(const Case& c, bool multi) {
  MethodRun out;
  out.method = multi ? "brepextrema-mt" : "brepextrema";
  out.setup = 0;
  for (size_t i = 0; i < c.placements.size(); ++i) {
    Sample s;
    if (i % c.brep_every == 0) {
      const TopoDS_Shape b = c.b.Moved(TopLoc_Location(c.placements[i]));
      const double q0 = now();
      BRepExtrema_DistShapeShape d;
      d.SetMultiThread(multi);
      d.LoadS1(c.a);
      d.LoadS2(b);
      d.Perform();
      const double dt = now() - q0;
      if (d.IsDone() && d.NbSolution() > 0) {
        s.value = d.Value();
        // Its points lie on the shapes (checked in the report's oracle column), but where one
        // solid lies inside the other it answers 0 for the volumes (InnerSolution), which is
        // not the distance of the boundaries we measure (a tube in a tube): no oracle there.
        s.verified = !d.InnerSolution();
      }
      s.warm = s.warm_min = s.warm_max = dt;  // no state to warm: every query is a cold one
      if (std::isnan(out.cold)) out.cold = dt;
    }
    out.samples.push_back(s);
  }
  return out;
}

// --- FCL on tessellations ---------------------------------------------------------
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Mesh> mesh_of(const TopoDS_Shape& shape, double deflection, long& triangles) {
  TopoDS_Shape s = BRepBuilderAPI_Copy(shape).Shape();
  BRepMesh_IncrementalMesh(s, deflection, false, 0.5, true);
  std::vector<fcl::Vector3d> v;
  std::vector<fcl::Triangle> t;
  for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next()) {
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(TopoDS::Face(e.Current()), loc);
    if (tri.IsNull()) continue;
    const size_t base = v.size();
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(loc.Transformation());
      v.emplace_back(p.X(), p.Y(), p.Z());
    }
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int n1, n2, n3;
      tri->Triangle(i).Get(n1, n2, n3);
      t.emplace_back(base + n1 - 1, base + n2 - 1, base + n3 - 1);
    }
  }
  triangles += long(t.size());
  auto m = std::make_shared<Mesh>();
  m->beginModel();
  m->addSubModel(v, t);
  m->endModel();
  return m;
}

MethodRun run_fcl(const Case& c, double rel_deflection, const std::string& label) {
  MethodRun out;
  out.method = label;
  const double size = std::max(shape_size(c.a), shape_size(c.b));
  const double t0 = now();
  auto ma = mesh_of(c.a, rel_deflection * size, out.triangles);
  auto mb = mesh_of(c.b, rel_deflection * size, out.triangles);
  out.setup = now() - t0;
  out.memory_mb = double(out.triangles) * (3 * 8 * 3 + 200) / 1048576.0;  // vertices and BV nodes, roughly
  fcl::CollisionObjectd oa(ma), ob(mb);
  for (size_t i = 0; i < c.placements.size(); ++i) {
    Sample s;
    const gp_Trsf& p = c.placements[i];
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) tf.linear()(r, k) = p.Value(r + 1, k + 1);
      tf.translation()(r) = p.Value(r + 1, 4);
    }
    ob.setTransform(tf);
    std::vector<double> t;
    for (int k = 0; k < c.repeats + (i == 0); ++k) {
      fcl::DistanceRequestd req(true);
      fcl::DistanceResultd res;
      const double q0 = now();
      fcl::distance(&oa, &ob, req, res);
      const double dt = now() - q0;
      s.value = res.min_distance;
      if (i == 0 && k == 0) out.cold = out.setup + dt;
      else t.push_back(dt);
    }
    s.warm = median(t); s.warm_min = *std::min_element(t.begin(), t.end()); s.warm_max = *std::max_element(t.begin(), t.end());
    out.samples.push_back(s);
  }
  return out;
}

// --- dense sampling: an upper bound from points on both surfaces -------------------
double dense_sampling(const TopoDS_Shape& a, const TopoDS_Shape& b, const gp_Trsf& place, int n) {
  auto samples = [n](const TopoDS_Shape& s, const gp_Trsf* t) {
    std::vector<gp_Pnt> out;
    for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next()) {
      const TopoDS_Face f = TopoDS::Face(e.Current());
      double u0, u1, v0, v1;
      BRepTools::UVBounds(f, u0, u1, v0, v1);
      BRepTopAdaptor_FClass2d cls(f, 1e-9);
      const Handle(Geom_Surface) g = BRep_Tool::Surface(f);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          const gp_Pnt2d uv(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n);
          if (cls.Perform(uv) == TopAbs_OUT) continue;
          gp_Pnt p = g->Value(uv.X(), uv.Y());
          if (t) p.Transform(*t);
          out.push_back(p);
        }
    }
    return out;
  };
  const auto pa = samples(a, nullptr), pb = samples(b, &place);
  double best = INFINITY;
  for (const gp_Pnt& p : pa)
    for (const gp_Pnt& q : pb) best = std::min(best, p.SquareDistance(q));
  return std::sqrt(best);
}

// --- cases ---------------------------------------------------------------------------
std::vector<gp_Trsf> random_placements(const TopoDS_Shape& s, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), off(0.55, 0.9);
  const double size = shape_size(s);
  std::vector<gp_Trsf> out;
  for (int i = 0; i < n; ++i) {
    gp_Trsf r, t;
    r.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(std::cos(ang(rng)), std::sin(ang(rng)), 0.5)), ang(rng));
    const double a = ang(rng);
    t.SetTranslation(gp_Vec(off(rng) * size * std::cos(a), off(rng) * size * std::sin(a), 0.1 * size * std::sin(3 * a)));
    out.push_back(t * r);
  }
  return out;
}

// A part moving past its copy: turning 0.6 rad about z while it slides in, from 0.9 to
// 0.6 of its size away, weaving across.
std::vector<gp_Trsf> moving_path(const TopoDS_Shape& shape, int n) {
  const double size = shape_size(shape);
  std::vector<gp_Trsf> path;
  for (int i = 0; i < n; ++i) {
    const double f = i / 199.0;
    gp_Trsf r, t;
    r.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 0.6 * f);
    t.SetTranslation(gp_Vec(size * (0.9 - 0.3 * f), 0.2 * size * std::sin(4 * f), 0.05 * size));
    path.push_back(t * r);
  }
  return path;
}

std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) o += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return o + "\"";
}

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);  // round-trips a double: runs compare bit for bit
  return b;
}

std::string json_object(const std::map<std::string, double>& m) {
  std::string out = "{";
  for (const auto& [k, v] : m) out += (out.size() > 1 ? ", " : "") + json_str(k) + ": " + num(v);
  return out + "}";
}

// The report's cases: the paper's surfaces, solid pairs, the continuum fits, contact and
// interference, and a moving part.
std::vector<Case> report_cases(bool quick) {
  std::vector<Case> cases;
  using namespace clearance::bench;
  const TopoDS_Shape up = upper_surface(), low = lower_surface(false), low_trim = lower_surface(true);
  cases.push_back({"paper surfaces (Table 1)", "surfaces", low, up, table_positions(), 1, 3});
  cases.push_back({"paper surfaces, trimmed (Table 3)", "surfaces", low_trim, up, table_positions(), 1, 3});
  cases.push_back({"paper surfaces sweep (Fig. 16)", "sweep", low, up, sweep_positions(quick ? 10 : 60), 10, 1});
  const fs::path shared = fs::path(CLEARANCE_SHARED_MODELS);
  struct Solid { const char* file; int placements; int brep_every; };
  const Solid solids[] = {{"OCCT/CrankArm.brep", 6, 2}, {"gmsh/wrenchnut.stp", 6, 2}, {"brlcad-nist/NIST_MBE_PMI_5.stp", 4, 4},
                          {"gmsh/917_fusee.stp", 4, 4}};
  for (const Solid& s : solids) {
    fs::path p = shared / s.file;
    if (!fs::exists(p)) continue;
    const TopoDS_Shape shape = brep::read_shape_file(p.string());
    cases.push_back({std::string(s.file) + " vs moved copy", "solids", shape, shape,
                     random_placements(shape, quick ? 2 : s.placements, 7), s.brep_every, 3});
  }
  // Fits along a continuum of closest points (tests/cpp/fits.h), as they are fitted.
  for (const clearance::test::Fit& f : clearance::test::fits())
    cases.push_back({std::string("fit: ") + f.name, "fit", f.outer, f.inner, {gp_Trsf()}, 1, 3});
  {  // Contact and interference: the answer is 0, to be decided fast.
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
    gp_Trsf beside, into;
    beside.SetTranslation(gp_Vec(10, 2, 3));  // face to face
    into.SetTranslation(gp_Vec(7, 2, 3));     // 3 deep
    cases.push_back({"contact: box against a box, face to face", "contact", box, box, {beside}, 1, 3});
    cases.push_back({"interference: box into a box", "contact", box, box, {into}, 1, 3});
    const fs::path crank = shared / "OCCT/CrankArm.brep";
    if (fs::exists(crank)) {
      const TopoDS_Shape shape = brep::read_shape_file(crank.string());
      gp_Trsf shift;
      shift.SetTranslation(gp_Vec(0.01 * shape_size(shape), 0, 0));
      cases.push_back({"interference: CrankArm.brep into its copy moved 1%", "contact", shape, shape, {shift}, 1, 3});
    }
  }
  {  // moving part: CrankArm (or the bundled bracket) along a path of 200 placements
    fs::path p = shared / "OCCT/CrankArm.brep";
    if (!fs::exists(p)) p = fs::path(CLEARANCE_TEST_DATA) / "bracket.iges";
    const TopoDS_Shape shape = brep::read_shape_file(p.string());
    cases.push_back({"moving part: " + p.filename().string() + ", 200 placements", "moving", shape, shape,
                     moving_path(shape, quick ? 20 : 200), 1000, 1});
  }
  return cases;
}

// Issue 29's set (--unseen): solids none of the report's cases tune for, each against a
// copy at three placements of their own, at FCL's accuracy (5e-5) and at 1e-6, against
// FCL on the fine tessellation and one-thread BRepExtrema; and two moving parts.
std::vector<Case> unseen_cases(bool quick) {
  std::vector<Case> cases;
  const fs::path shared = fs::path(CLEARANCE_SHARED_MODELS);
  const char* files[] = {"gmsh/U_Joint_2.stp", "gmsh/as1-tu-203.stp", "OCCT/Motor-c.brep", "OCCT/hammer.iges",
                         "ansys-example-data/bracket.iges", "OCCT/bearing.iges", "brlcad-nist/NIST_MBE_PMI_2.stp"};
  for (const char* file : files) {
    const fs::path p = shared / file;
    if (!fs::exists(p)) continue;
    const TopoDS_Shape shape = brep::read_shape_file(p.string());
    cases.push_back({std::string(file) + " vs moved copy", "unseen", shape, shape, random_placements(shape, 3, 29), 1, 3});
  }
  for (const char* file : {"OCCT/CrankArm.brep", "gmsh/U_Joint_2.stp"}) {
    const fs::path p = shared / file;
    if (!fs::exists(p)) continue;
    const TopoDS_Shape shape = brep::read_shape_file(p.string());
    cases.push_back({"moving part: " + p.filename().string(), "moving", shape, shape, moving_path(shape, quick ? 20 : 200), 1000, 1});
  }
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json = "build/bench/results.json";
  bool quick = false, ours_only = false, unseen = false;
  int repeats = 0;  // 0: each case's own
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else if (!std::strcmp(argv[i], "--quick")) quick = true;
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--ours")) ours_only = true;
    else if (!std::strcmp(argv[i], "--unseen")) unseen = true;
    else if (!std::strcmp(argv[i], "--device-levels")) g_device_levels = true;
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc && std::atoi(argv[i + 1]) > 0) repeats = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: clearance_query_bench [--json OUT.json] [--quick] [--only TEXT] [--ours] [--unseen] [--repeats N] [--device-levels]\n");
      return 2;
    }
  }
  const double rel_tol = 1e-6;
  std::vector<Case> cases = unseen ? unseen_cases(quick) : report_cases(quick);
  if (!only.empty())
    cases.erase(std::remove_if(cases.begin(), cases.end(), [&](const Case& c) { return c.name.find(only) == std::string::npos; }),
                cases.end());
  if (repeats > 0)
    for (Case& c : cases) c.repeats = repeats;
  const double peak = clearance::bench::measure_peak_flops();
  std::ostringstream js;
  js << "{\"peak_gflops\": " << num(peak / 1e9) << ", \"relative_tolerance\": " << num(rel_tol) << ", \"cases\": [";
  for (size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    const double size = std::max(shape_size(c.a), shape_size(c.b));
    int fa = 0, fb = 0;
    for (TopExp_Explorer e(c.a, TopAbs_FACE); e.More(); e.Next()) ++fa;
    for (TopExp_Explorer e(c.b, TopAbs_FACE); e.More(); e.Next()) ++fb;
    std::printf("\n== %s: %d vs %d faces, size %.4g, %zu placements\n", c.name.c_str(), fa, fb, size, c.placements.size());
    std::fflush(stdout);
    std::vector<MethodRun> runs;
    if (unseen) {  // the CPU backend at both tolerances; one-thread BRepExtrema; FCL fine
      runs.push_back(run_ours(c, "cpu", 5e-5, "-5e-05"));
      runs.push_back(run_ours(c, "cpu", rel_tol));
      if (c.kind != "moving" && !ours_only) runs.push_back(run_brep(c, false));
      if (!ours_only) runs.push_back(run_fcl(c, 1e-4, "fcl-fine"));
    } else {
      for (const char* d : {"cpu", "opencl"}) {
        try {
          runs.push_back(run_ours(c, d, rel_tol));
        } catch (const std::exception& e) {
          std::printf("  ours on %s: %s\n", d, e.what());
        }
      }
      if (c.kind != "moving" && !ours_only) {
        runs.push_back(run_brep(c, false));
        runs.push_back(run_brep(c, true));
      }
      if (!ours_only) {
        runs.push_back(run_fcl(c, 1e-3, "fcl-coarse"));
        runs.push_back(run_fcl(c, 1e-4, "fcl-fine"));
      }
    }
    // Dense sampling at the first placement of each non-moving case: another verified upper bound.
    double dense = NAN;
    if ((c.kind == "surfaces" || c.kind == "sweep") && !ours_only) dense = dense_sampling(c.a, c.b, c.placements[0], quick ? 60 : 150);
    for (const MethodRun& r : runs)
      std::printf("  %-16s cold %9.4f s  warm median %9.5f s  first value %.9g\n", r.method.c_str(), r.cold,
                  median([&] { std::vector<double> w; for (const Sample& s : r.samples) if (!std::isnan(s.warm)) w.push_back(s.warm); return w; }()),
                  r.samples.empty() ? NAN : r.samples[0].value);
    if (!std::isnan(dense)) std::printf("  dense sampling at placement 1: %.9g\n", dense);
    js << (ci ? "," : "") << "\n {\"name\": " << json_str(c.name) << ", \"kind\": " << json_str(c.kind) << ", \"size\": " << num(size)
       << ", \"faces\": [" << fa << ", " << fb << "], \"placements\": " << c.placements.size() << ", \"dense_first\": " << num(dense)
       << ", \"runs\": [";
    for (size_t ri = 0; ri < runs.size(); ++ri) {
      const MethodRun& r = runs[ri];
      js << (ri ? "," : "") << "\n  {\"method\": " << json_str(r.method) << ", \"device\": " << json_str(r.device)
         << ", \"cold\": " << num(r.cold) << ", \"setup\": " << num(r.setup) << ", \"memory_mb\": " << num(r.memory_mb)
         << ", \"triangles\": " << r.triangles << ", \"samples\": [";
      for (size_t si = 0; si < r.samples.size(); ++si) {
        const Sample& s = r.samples[si];
        js << (si ? "," : "") << "{\"value\": " << num(s.value) << ", \"lower\": " << num(s.lower) << ", \"upper\": " << num(s.upper)
           << ", \"warm\": " << num(s.warm) << ", \"warm_min\": " << num(s.warm_min) << ", \"warm_max\": " << num(s.warm_max)
           << ", \"verified\": " << (s.verified ? "true" : "false") << ", \"reached\": " << (s.reached ? "true" : "false")
           << ", \"stop\": " << json_str(s.stop) << ", \"stages\": " << json_object(s.stages)
           << ", \"counters\": " << json_object(s.counters) << ", \"levels\": [";
        for (size_t li = 0; li < s.levels.size(); ++li) js << (li ? ", " : "") << s.levels[li];
        js << "]}";
      }
      js << "]}";
    }
    js << "]}";
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  js << "\n], \"peak_rss_mb\": " << num(ru.ru_maxrss / 1024.0) << "}\n";
  fs::create_directories(fs::path(json).parent_path());
  FILE* f = std::fopen(json.c_str(), "w");
  if (!f) { std::fprintf(stderr, "cannot write %s\n", json.c_str()); return 2; }
  std::fputs(js.str().c_str(), f);
  std::fclose(f);
  std::printf("\nwrote %s\n", json.c_str());
  return 0;
}
