// prepare(): the stages of docs/ARCHITECTURE.md, "Preparation", timed: plan the grids, evaluate them,
// classify cells against the trims, bound K and build the leaf boxes, build
// the hierarchy, fill the voxels, and keep the static arrays on the device.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "clearance/errors.h"
#include "compute/cpu/thread_pool.h"
#include "compute/select.h"
#include "model/surface_fit.h"
#include "prepare/body_layout.h"
#include "prepare/moved_boxes.h"
#include "query/bounds/continuum.h"
#include "trims/trim_clip.h"
#include "prepare/voxel_occupancy.h"

namespace clearance {

NetBox net_box(const Face& f) {
  NetBox box;
  for (const Vec4& q : f.surface.poles) {
    const double x[3] = {q.x / q.w, q.y / q.w, q.z / q.w};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(x[k])) return {};
      box.lo[k] = std::min(box.lo[k], x[k]);
      box.hi[k] = std::max(box.hi[k], x[k]);
    }
  }
  return box;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Bytes per cell of the prepared arrays, for the memory budget: grid point
// (24 + 12 normal), K (16), class (1), leaf and parent boxes in both frames
// (2 x 24 x 4/3), children (16 x 4/3), voxel lists (~8), the boundary cells' pieces (12,
// their points apart), the leaf discs (40).
constexpr double kBytesPerCell = 24 + 12 + 16 + 1 + 64 + 22 + 8 + 12 + 40;

size_t budget_from_env(size_t fallback) {
  const char* env = std::getenv("CLEARANCE_MEMORY_BUDGET_MB");
  if (!env || !*env) return fallback;
  const double mb = std::atof(env);
  return mb > 0 ? size_t(mb * (1 << 20)) : fallback;
}

template <class T>
size_t bytes(const std::vector<T>& v) {
  return sizeof(T) * v.size();
}

}  // namespace

namespace {

// The boundary cells' pieces inside their trims, clipped once here in the body frame
// (as the query clips its patches): a refit boxes their points rather than the whole
// cell (Body::pieces), and each query's patches place them (Body::piece_ends).
void clip_boundary_cells(Body& body) {
  Body::Parts& b = body.parts();
  const auto& t = b.tables;
  std::vector<int> boundary;
  for (int c = 0; c < t.ncells; ++c)
    if (b.grid.classes[c] == CELL_BOUNDARY) boundary.push_back(c);
  std::vector<TrimClip> clips(boundary.size());
  compute::run_chunks(int(boundary.size()), 16, [&](int begin, int end) {
    for (int n = begin; n < end; ++n) {
      const int c = boundary[n];
      const int fi = int(std::upper_bound(t.cell_first.begin(), t.cell_first.end(), c) - t.cell_first.begin()) - 1;
      const CellGeometry g = cell_geometry(body, fi, c - t.faces[fi].cell);
      clips[n] = clip_to_trims(b.trims.index[fi], g.rect, g.corner);
    }
  });
  compute::CellPieces& out = b.grid.pieces;
  out = {};
  b.grid.piece_ends_first.clear();
  b.grid.piece_ends.clear();
  if (boundary.empty()) return;
  out.first.assign(t.ncells + 1, 0);
  out.grow.assign(t.ncells, 0.0f);
  b.grid.piece_ends_first.assign(t.ncells + 1, 0);
  size_t n = 0;
  for (int c = 0; c < t.ncells; ++c) {
    out.first[c] = int(out.points.size() / 3);
    b.grid.piece_ends_first[c] = int(b.grid.piece_ends.size());
    if (n == boundary.size() || boundary[n] != c) continue;
    const TrimClip& clip = clips[n++];
    for (const Vec3& p : clip.points) out.points.insert(out.points.end(), {p.x, p.y, p.z});  // none: an empty clip
    b.grid.piece_ends.insert(b.grid.piece_ends.end(), clip.ends.begin(), clip.ends.end());
    out.grow[c] = compute::round_up(clip.radius);
  }
  out.first[t.ncells] = int(out.points.size() / 3);
  b.grid.piece_ends_first[t.ncells] = int(b.grid.piece_ends.size());
}

// The device stages, from the laid-out tables to the resident arrays: all that a
// change of backend has to redo.
void run_device_stages(Body& body, std::shared_ptr<compute::Backend> backend) {
  Body::Parts& b = body.parts();
  b.backend = std::move(backend);
  PrepareTimes& times = b.summary.times;
  auto t0 = std::chrono::steady_clock::now();
  b.backend->grid_points(b.tables, b.grid.points, b.grid.normals);
  times.grid = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  b.backend->classify_cells(b.tables, b.grid.classes);
  times.classify = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  b.backend->leaf_cells(b.tables, b.grid.points, b.grid.classes, b.grid.k, b.hierarchy.nodes);
  b.hierarchy.discs = cell_discs(body);
  times.leaves = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  b.backend->build_parents(b.tables, b.hierarchy.nodes);
  b.tables.children = node_children(b.tables, b.hierarchy.faces, b.grid.classes);
  b.hierarchy.node_rep = node_representatives(b.model, b.tables, b.hierarchy.faces, b.grid.classes);
  times.hierarchy = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  b.voxels = fill_voxels(body);
  times.voxels = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  clip_boundary_cells(body);
  b.resident = b.backend->make_resident(b.tables, b.grid.points, b.grid.classes, b.grid.k, b.grid.pieces);
  b.backend->refit(b.tables, *b.resident, b.placement, b.hierarchy.placed);
  b.hierarchy.refit_placement = b.placement;
  std::vector<int> roots;
  for (const FaceGrid& g : b.hierarchy.faces)
    if (!compute::box_is_empty(b.hierarchy.placed[g.level_offset.back()])) roots.push_back(g.level_offset.back());
  b.hierarchy.face_tree = build_face_tree(roots, b.hierarchy.placed);
  times.resident = seconds_since(t0);
}

// A face's elementary surface (Face::analytic) lets the query bound a whole face
// pair at once: a claim a model from elsewhere may get wrong. Every grid point of
// the face must lie on it, to rounding; a face whose points do not loses the claim.
void check_analytic(Body& body) {
  Body::Parts& b = body.parts();
  const compute::Motion identity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const double scale = b.model.size > 0 ? b.model.size : 1.0;
  for (size_t fi = 0; fi < b.model.faces.size(); ++fi) {
    Analytic& a = b.model.faces[fi].analytic;
    if (a.kind == Analytic::Kind::none) continue;
    const auto& f = b.tables.faces[fi];
    const bool unit_axis = a.kind == Analytic::Kind::sphere || std::fabs(norm(a.axis) - 1) < 1e-12;
    bool on = unit_axis;
    for (int g = f.grid; on && g < f.grid + (f.nu + 1) * (f.nv + 1); ++g) {
      const Vec3 p{b.grid.points[3 * g], b.grid.points[3 * g + 1], b.grid.points[3 * g + 2]};
      on = point_floor(a, identity, p) <= 1e-9 * (scale + norm(p));
    }
    if (!on) a = Analytic{};
  }
}

// The faces without one: a plane their NURBS is exactly (then checked as OCCT's are),
// else a cylinder it lies on within a proven deviation (Face::fit).
void recognize_surfaces(Model& model) {
  for (Face& f : model.faces)
    if (f.analytic.kind == Analytic::Kind::none && !f.approximated && !f.free_edge && !f.free_vertex &&
        !fit_plane(f.surface, f.analytic))
      fit_cylinder(f.surface, f.fit);
}

// The counts and memory of a prepared body.
void summarize_body(Body& body) {
  Body::Parts& b = body.parts();
  BodySummary& s = b.summary;
  s.faces = int(b.model.faces.size());
  s.cells = b.tables.ncells;
  s.grid_points = b.tables.npoints;
  s.nodes = b.tables.nnodes;
  for (int c = 0; c < b.tables.ncells; ++c) {
    s.inside_cells += b.grid.classes[c] == CELL_INSIDE;
    s.boundary_cells += b.grid.classes[c] == CELL_BOUNDARY;
    s.outside_cells += b.grid.classes[c] == CELL_OUTSIDE;
    if (b.grid.classes[c] != CELL_OUTSIDE) s.max_k_dist = std::max(s.max_k_dist, double(b.grid.k[4 * c + 3]));
  }
  for (size_t v = 0; v + 1 < b.voxels.first.size(); ++v) s.occupied_voxels += b.voxels.first[v + 1] > b.voxels.first[v];
  const auto& t = b.tables;
  s.memory_bytes = bytes(b.grid.points) + bytes(b.grid.normals) + bytes(b.grid.classes) + bytes(b.grid.k) + bytes(b.hierarchy.discs) + bytes(b.hierarchy.nodes) +
                   bytes(b.hierarchy.placed) + bytes(b.hierarchy.refit) + bytes(t.children) + bytes(t.knots) + bytes(t.poles) + bytes(t.lines) +
                   bytes(t.segs) + bytes(t.span_bounds) + bytes(t.faces) + bytes(b.voxels.first) + bytes(b.voxels.faces) +
                   bytes(b.grid.pieces.first) + bytes(b.grid.pieces.points) + bytes(b.grid.pieces.grow) + bytes(b.grid.piece_ends_first) +
                   bytes(b.grid.piece_ends) + bytes(b.hierarchy.face_tree.children) + bytes(b.hierarchy.face_tree.root) + bytes(b.hierarchy.face_tree.boxes);
  s.device = b.backend->name();
}

}  // namespace

// Plans the grids to the memory budget, lays out the tables, then runs the device
// stages. The default device falls back to the CPU backend when the OpenCL device
// fails mid-way (out of memory, a lost device): with a one-line notice, and the
// same answers, since both backends run the same element functions.
std::shared_ptr<Body> prepare(Model model, const PrepareOptions& options) {
  if (model.faces.empty()) {
    std::string why;  // what could not be converted, and why
    for (const ElementIssue& f : model.failed) why += (why.empty() ? ": " : "; ") + f.element + ": " + f.reason;
    throw InputError("the model has no convertible faces to prepare" + why);
  }
  // A model need not come from OCCT: every surface and trim is checked before any bound rests on it.
  for (const Face& f : model.faces) {
    const std::string why = validate(f.surface);
    if (!why.empty()) throw InputError(element_name(f) + ": " + why);
    for (const TrimLoop& l : f.loops)
      for (const Vec2& p : l.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
          throw InputError(element_name(f) + ": a trim point with a NaN or infinite coordinate");
    if (!(f.allowance >= 0) || !std::isfinite(f.allowance))
      throw InputError(element_name(f) + ": its approximation allowance is not a finite, non-negative number");
    // The refinement halves a free edge along s only, and a free vertex not at all,
    // with K scaled to match: right only if the surface does not move there.
    const NurbsSurface& s = f.surface;
    for (int i = 0; i < s.count_u && (f.free_edge || f.free_vertex); ++i)
      for (int j = 0; j < s.count_v; ++j) {
        const Vec4 &p = s.pole(i, j), &q = f.free_vertex ? s.pole(0, 0) : s.pole(i, 0);
        if (p.x != q.x || p.y != q.y || p.z != q.z || p.w != q.w)
          throw InputError(element_name(f) + ": a free " + (f.free_vertex ? "vertex's surface is not a point"
                                                                            : "edge's surface varies along t"));
      }
  }
  const auto t_start = std::chrono::steady_clock::now();
  auto body = std::make_shared<Body>();
  Body::Parts& b = body->parts();
  b.options = options;
  auto backend = compute::select_backend(options.device);
  const size_t budget = budget_from_env(options.memory_budget);
  PrepareTimes& times = b.summary.times;
  // Plan: relax the target until the body fits the budget.
  auto t0 = std::chrono::steady_clock::now();
  const double scale = model.size > 0 ? model.size : 1.0;
  double target = options.deviation_target * scale, extent = options.max_cell_extent * scale;
  std::vector<GridPlan> plans;
  for (int attempt = 0;; ++attempt) {
    plans.clear();
    double cells = 0;
    for (const Face& f : model.faces) {
      plans.push_back(plan_grid(f, target, extent, options.min_cells, options.max_cells_per_face));
      cells += double(plans.back().us.size() - 1) * double(plans.back().vs.size() - 1);
    }
    // The voxel index is a fixed cost: one int per voxel; so is the faces' tree, a box,
    // four children and a root per node, 4/3 nodes per face.
    const double fixed = 4.0 * std::pow(double(std::max(1, options.voxels)), 3) + (24 + 16 + 4) * 4.0 / 3 * model.faces.size();
    if (cells * kBytesPerCell + fixed <= double(budget)) break;
    if (attempt > 30) throw InputError("the memory budget is too small for this model even at the coarsest grid");
    target *= 4;  // halves the cell size needed per direction
    extent *= 2;
  }
  recognize_surfaces(model);
  b.model = std::move(model);
  for (const Face& f : b.model.faces) b.allowance = std::max(b.allowance, f.allowance);
  lay_out_body(b.model, plans, b.tables, b.hierarchy.faces);
  for (const Face& f : b.model.faces) {
    b.trims.index.emplace_back(trim_segments(f));
    std::array<double, 4>& d = b.trims.domains.emplace_back();
    face_domain(f, d[0], d[1], d[2], d[3]);
    b.nets.push_back(net_box(f));
  }
  b.summary.deviation_target = target;
  times.plan = seconds_since(t0);

  compute::retry_on_cpu([&] { run_device_stages(*body, backend); }, [&](const std::string& why) {
    if (!options.device.empty() || backend->kind() == BackendKind::cpu) return false;
    backend = compute::fall_back_to_cpu_backend(why);
    return true;
  });
  check_analytic(*body);
  times.total = seconds_since(t_start);
  summarize_body(*body);
  return body;
}

bool fall_back_to_cpu(Body& body_, const std::string& why) {
  Body::Parts& body = body_.parts();
  if (!body.options.device.empty()) return false;
  if (body.backend->kind() == BackendKind::cpu) return true;
  auto cpu = compute::fall_back_to_cpu_backend(why);
  auto resident = cpu->make_resident(body.tables, body.grid.points, body.grid.classes, body.grid.k, body.grid.pieces);  // before anything changes
  body.backend = std::move(cpu);
  body.resident = std::move(resident);
  body.summary.device = body.backend->name();
  return true;
}

BodySummary summarize(const Body& body) { return body.summary(); }

const Model& model_of(const Body& body) { return body.model(); }

const std::array<double, 12>& placement_of(const Body& body) { return body.placement(); }

bool placed_faces_box(const Body& body, Vec3& lo, Vec3& hi) {
  compute::Box all = compute::empty_box();
  for (const FaceGrid& g : body.hierarchy().faces) all = compute::box_union(all, body.hierarchy().placed[g.level_offset.back()]);
  if (compute::box_is_empty(all)) return false;
  lo = {all.lo[0], all.lo[1], all.lo[2]};
  hi = {all.hi[0], all.hi[1], all.hi[2]};
  return true;
}

void set_placement(Body& placed_body, const std::array<double, 12>& motion) {
  Body::Parts& body = placed_body.parts();
  // Where it already is, the body is left untouched: no refit, and no write that a
  // query running on it from another thread could see (a batch of pairs shares bodies).
  if (motion == body.placement && !body.hierarchy.placed.empty()) return;
  // A placement is a rigid motion: finite, and R orthonormal with det +1 (to rounding).
  for (double x : motion)
    if (!std::isfinite(x)) throw InputError("the placement has a NaN or infinite number");
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += motion[3 * k + i] * motion[3 * k + j];
      worst = std::max(worst, std::fabs(d - (i == j ? 1.0 : 0.0)));
    }
  const double det = motion[0] * (motion[4] * motion[8] - motion[5] * motion[7]) -
                     motion[1] * (motion[3] * motion[8] - motion[5] * motion[6]) +
                     motion[2] * (motion[3] * motion[7] - motion[4] * motion[6]);
  if (worst > 1e-9 || det < 0)
    throw InputError("the placement is not a rigid motion (rotation not orthonormal, or a mirror): scaling "
                     "and shearing would void the prepared bounds");
  // Boxes and placement change together: a failed refit leaves the body as it was.
  std::vector<compute::Box> placed;
  if (near_placement(body.hierarchy.refit_placement, motion)) {
    // From the refit's boxes: `placed` itself until the first move, which keeps them aside.
    BodyHierarchy& h = body.hierarchy;
    move_boxes(h.refit.empty() ? h.placed : h.refit, h.refit_placement, motion, placed);
    if (h.refit.empty()) h.refit.swap(h.placed);
    h.placed.swap(placed);
    refit_face_tree(body.hierarchy.face_tree, body.hierarchy.placed);
    body.placement = motion;
    return;
  }
  // A refit of fewer cells than this runs on the host whatever the body's device: its
  // boxes come back to the host for the traversal anyway, and a launch with that copy
  // costs more than the host's loop (PoCL: 1.2 ms against 0.3 ms for CrankArm's 30k
  // cells). Same element function, same boxes.
  constexpr int kDeviceMinRefitCells = 1 << 20;
  const std::shared_ptr<compute::Backend> host = compute::host_backend();
  if (body.tables.ncells < kDeviceMinRefitCells && body.backend != host) {
    host->refit(body.tables, *host->make_resident(body.tables, body.grid.points, body.grid.classes, body.grid.k, body.grid.pieces), motion,
                placed);
  } else {
    compute::retry_on_cpu([&] { body.backend->refit(body.tables, *body.resident, motion, placed); },
                          [&](const std::string& why) { return fall_back_to_cpu(placed_body, why); });
  }
  std::vector<compute::Box>().swap(body.hierarchy.refit);  // `placed` holds this refit's boxes
  body.hierarchy.refit_placement = motion;
  body.hierarchy.placed.swap(placed);
  refit_face_tree(body.hierarchy.face_tree, body.hierarchy.placed);
  body.placement = motion;
}

}  // namespace clearance
