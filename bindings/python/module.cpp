// clearance._core: conversions and .def lines only. Shapes arrive as BREP
// strings (Part.Shape.exportBrepToString()) or file paths.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>

#include <BRepTools.hxx>

#include "clearance/body.h"
#include "clearance/devices.h"
#include "clearance/distance.h"
#include "clearance/errors.h"
#include "clearance/measure.h"
#include "clearance/shape_io.h"
#include "clearance/version.h"

namespace py = pybind11;
using namespace clearance;

namespace {

py::dict face_summary(const Face& f) {
  int holes = 0;
  double trim_dev = 0;
  for (const TrimLoop& l : f.loops) { holes += !l.outer; trim_dev = std::max(trim_dev, l.deviation); }
  py::dict d;
  d["id"] = f.id;
  d["name"] = element_name(f);
  d["surface_type"] = f.surface_type;
  d["degree"] = py::make_tuple(f.surface.degree_u, f.surface.degree_v);
  d["poles"] = py::make_tuple(f.surface.count_u, f.surface.count_v);
  d["rational"] = f.surface.rational;
  d["trim_loops"] = int(f.loops.size());
  d["holes"] = holes;
  d["edges"] = int(f.edges.size());
  d["trim_deviation"] = trim_dev;
  d["conversion_deviation"] = f.conversion_deviation;
  d["parametrization_kept"] = f.param_map.u.spans.empty() && f.param_map.v.spans.empty();
  d["map_exact"] = f.param_map.exact;
  d["reversed"] = f.reversed;
  return d;
}

py::dict model_summary(const Model& m) {
  py::list faces, failed;
  double dev = 0;
  for (const Face& f : m.faces) { faces.append(face_summary(f)); dev = std::max(dev, f.conversion_deviation); }
  for (const ElementIssue& f : m.failed) {
    py::dict d;
    d["name"] = f.element;
    d["reason"] = f.reason;
    failed.append(d);
  }
  py::dict d;
  d["faces"] = faces;
  d["failed"] = failed;
  d["face_count"] = m.face_count;
  d["edge_count"] = m.edge_count;
  d["size"] = m.size;
  d["max_deviation"] = dev;
  return d;
}

PrepareOptions options_from(const py::dict& d) {
  PrepareOptions o;
  if (d.contains("device") && !d["device"].is_none()) o.device = d["device"].cast<std::string>();
  if (d.contains("deviation_target") && !d["deviation_target"].is_none()) o.deviation_target = d["deviation_target"].cast<double>();
  if (d.contains("memory_budget_mb") && !d["memory_budget_mb"].is_none())
    o.memory_budget = size_t(d["memory_budget_mb"].cast<double>() * (1 << 20));
  if (d.contains("voxels") && !d["voxels"].is_none()) o.voxels = d["voxels"].cast<int>();
  return o;
}

using brep::PreparedShape;

std::shared_ptr<PreparedShape> prepare_shape(const TopoDS_Shape& shape, const py::dict& options) {
  const PrepareOptions o = options_from(options);
  py::gil_scoped_release release;  // preparation runs without holding Python up
  return brep::prepare_shape(shape, o);
}

py::tuple vec(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

std::optional<double> unset_below_zero(double x) { return x < 0 ? std::nullopt : std::optional<double>(x); }

// The request as Python passes it: keyword arguments, None for "the default".
DistanceRequest make_request(std::optional<double> tolerance, double relative_tolerance, std::optional<double> time_limit,
                             std::optional<double> minimum_clearance, std::optional<long> max_pairs,
                             std::optional<double> memory_budget_mb, const py::object& cancel,
                             std::optional<std::array<double, 6>> seed) {
  DistanceRequest r;
  if (seed) {  // (face_a, s_a, t_a, face_b, s_b, t_b): model faces and our parameters
    const auto& x = *seed;
    r.seed_face_a = int(x[0]), r.seed_st_a = {x[1], x[2]};
    r.seed_face_b = int(x[3]), r.seed_st_b = {x[4], x[5]};
  }
  if (tolerance) r.tolerance = *tolerance;
  r.relative_tolerance = relative_tolerance;
  if (time_limit) r.time_limit = *time_limit;
  if (minimum_clearance) r.minimum_clearance = *minimum_clearance;
  if (max_pairs) r.max_pairs = *max_pairs;
  if (memory_budget_mb) r.memory_budget = *memory_budget_mb * (1 << 20);
  if (!cancel.is_none()) {
    // Called between rounds with the GIL released around the query: take it back for the call.
    py::function f = cancel.cast<py::function>();
    r.cancelled = [f]() {
      py::gil_scoped_acquire gil;
      return f().cast<bool>();
    };
  }
  return r;
}

// The statistics as a dict, under the names the JSON and Result.stats["..."] use.
py::dict stats_dict(const DistanceStats& s) {
  py::dict st;
  st["pairs_per_level"] = s.pairs_per_level;
  st["leaf_pairs"] = s.leaf_pairs;
  st["candidate_face_pairs"] = s.candidate_face_pairs;
  st["broadphase_pairs"] = s.broadphase_pairs;
  st["refinement_rounds"] = s.refinements;
  st["time_voxels"] = s.t_voxels;
  st["time_traverse"] = s.t_traverse;
  st["time_refine"] = s.t_refine;
  st["time_polish"] = s.t_polish;
  st["time_total"] = s.t_total;
  st["device"] = s.device;
  return st;
}

// A warning as the Python API words it: which input it is about, then what.
std::string worded(const brep::Warning& w) {
  switch (w.about) {
    case brep::Warning::About::first: return "first: " + w.text;
    case brep::Warning::About::second: return "second: " + w.text;
    case brep::Warning::About::pair: break;
  }
  return w.text;
}

// An enum bound with its values' words: str() is what the JSON and the reports print.
template <class E>
void word_enum(py::enum_<E>& e) {
  // Replaces enum_'s own __str__ ("Status.contact"), which an added overload would not.
  e.attr("__str__") = py::cpp_function([](E v) { return std::string(describe(v)); }, py::name("__str__"), py::is_method(e));
}

}  // namespace

namespace {

// The words of a result: enums with their words as str(), and the one pass rule.
void bind_words(py::module_& m) {
  py::enum_<ContactStatus> status(m, "Status", "A pair's class (clearance/verdict.h); str() gives its word.");
  status.value("clear", ContactStatus::clear).value("contact", ContactStatus::contact)
      .value("interference", ContactStatus::interference).value("containment", ContactStatus::containment)
      .value("undetermined", ContactStatus::undetermined);
  word_enum(status);
  py::enum_<Decision> decision(m, "Decision", "The answer to a minimum clearance; str(): '', 'pass', 'fail'.");
  decision.value("none", Decision::none).value("passes", Decision::passes).value("fails", Decision::fails);
  word_enum(decision);
  py::enum_<StopReason> stop(m, "StopReason", "Why a query stopped where it did; str() words it.");
  stop.value("tolerance_met", StopReason::tolerance_met).value("decided", StopReason::decided)
      .value("refinement_cap", StopReason::refinement_cap).value("traversal_pair_cap", StopReason::traversal_pair_cap)
      .value("refinement_pair_cap", StopReason::refinement_pair_cap).value("time_limit", StopReason::time_limit)
      .value("cancelled", StopReason::cancelled).value("faces_left_out", StopReason::faces_left_out)
      .value("approximation_allowance", StopReason::approximation_allowance)
      .value("witness_moved", StopReason::witness_moved);
  word_enum(stop);
  py::enum_<BackendKind>(m, "BackendKind", "What ran a query: the C++ thread backend or an OpenCL device.")
      .value("cpu", BackendKind::cpu).value("opencl", BackendKind::opencl);
  m.def("meets_minimum", &meets_minimum, py::arg("status"), py::arg("lower"), py::arg("upper"),
        py::arg("minimum_clearance"), py::arg("tolerance"), py::arg("fastener") = false,
        "Whether a pair meets a minimum clearance: the one rule (clearance/verdict.h).");
  m.def("at_limit", &at_limit, py::arg("lower"), py::arg("upper"), py::arg("minimum_clearance"), py::arg("tolerance"),
        "A fit at its specification: the interval met the tolerance and holds the minimum clearance.");
}

// A query's counters and times.
void bind_stats(py::module_& m) {
  py::class_<DistanceStats>(m, "Stats", "A query's counters and times per stage; also readable as stats['time_total'].")
      .def_readonly("pairs_per_level", &DistanceStats::pairs_per_level, "hierarchy traversal, root pairs first")
      .def_readonly("leaf_pairs", &DistanceStats::leaf_pairs)
      .def_readonly("candidate_face_pairs", &DistanceStats::candidate_face_pairs)
      .def_readonly("broadphase_pairs", &DistanceStats::broadphase_pairs)
      .def_readonly("refinement_rounds", &DistanceStats::refinements)
      .def_readonly("pairs_bounded", &DistanceStats::pairs_bounded)
      .def_readonly("polishes", &DistanceStats::polishes).def_readonly("polish_gains", &DistanceStats::polish_gains)
      .def_readonly("time_voxels", &DistanceStats::t_voxels).def_readonly("time_traverse", &DistanceStats::t_traverse)
      .def_readonly("time_refine", &DistanceStats::t_refine).def_readonly("time_polish", &DistanceStats::t_polish)
      .def_readonly("time_total", &DistanceStats::t_total)
      .def_readonly("device", &DistanceStats::device).def_readonly("backend", &DistanceStats::backend)
      .def("as_dict", &stats_dict, "the names and values the JSON carries")
      .def("__getitem__", [](const DistanceStats& s, const std::string& key) -> py::object {
        py::dict d = stats_dict(s);
        if (!d.contains(key)) throw py::key_error(key);
        return d[py::str(key)]; })
      .def("__repr__", [](const DistanceStats& s) {
        return "<clearance.Stats " + std::to_string(s.t_total * 1e3) + " ms on " + s.device + ">"; });
}

// Prepared bodies: their summary and times, and preparing them.
void bind_bodies(py::module_& m) {
  py::class_<PrepareTimes>(m, "PrepareTimes", "Seconds per stage of a preparation.")
      .def_readonly("plan", &PrepareTimes::plan).def_readonly("grid", &PrepareTimes::grid)
      .def_readonly("classify", &PrepareTimes::classify).def_readonly("leaves", &PrepareTimes::leaves)
      .def_readonly("hierarchy", &PrepareTimes::hierarchy).def_readonly("voxels", &PrepareTimes::voxels)
      .def_readonly("resident", &PrepareTimes::resident).def_readonly("total", &PrepareTimes::total);
  py::class_<BodySummary>(m, "BodySummary", "What a prepared body holds: faces, cells by trim class, memory, stage times.")
      .def_readonly("faces", &BodySummary::faces).def_readonly("cells", &BodySummary::cells)
      .def_readonly("inside_cells", &BodySummary::inside_cells).def_readonly("boundary_cells", &BodySummary::boundary_cells)
      .def_readonly("outside_cells", &BodySummary::outside_cells).def_readonly("nodes", &BodySummary::nodes)
      .def_readonly("grid_points", &BodySummary::grid_points).def_readonly("occupied_voxels", &BodySummary::occupied_voxels)
      .def_readonly("memory_bytes", &BodySummary::memory_bytes)
      .def_readonly("deviation_target", &BodySummary::deviation_target, "absolute, after any relaxation for the memory budget")
      .def_readonly("max_k_dist", &BodySummary::max_k_dist, "the largest K_dist of a kept cell")
      .def_readonly("device", &BodySummary::device).def_readonly("times", &BodySummary::times)
      .def("__repr__", [](const BodySummary& s) {
        return "<clearance.BodySummary " + std::to_string(s.faces) + " faces, " + std::to_string(s.cells) + " cells, " +
               std::to_string(s.memory_bytes >> 10) + " KiB, " + s.device + ">";
      });
}

// What a query is asked: tolerance, limits, a decision, cancellation.
void bind_requests(py::module_& m) {
  py::class_<DistanceRequest>(m, "Request", "What a distance query is asked: tolerance, limits, a decision, cancellation.")
      .def(py::init(&make_request), py::arg("tolerance") = py::none(), py::arg("relative_tolerance") = 1e-6,
           py::arg("time_limit") = py::none(), py::arg("minimum_clearance") = py::none(), py::arg("max_pairs") = py::none(),
           py::arg("memory_budget_mb") = py::none(), py::arg("cancel") = py::none(), py::arg("seed") = py::none())
      .def_property_readonly("tolerance", [](const DistanceRequest& r) { return unset_below_zero(r.tolerance); },
                             "absolute; None: relative_tolerance times the size of both bodies' box")
      .def_readonly("relative_tolerance", &DistanceRequest::relative_tolerance)
      .def_property_readonly("time_limit", [](const DistanceRequest& r) {
        return r.time_limit > 0 ? std::optional<double>(r.time_limit) : std::nullopt; })
      .def_property_readonly("minimum_clearance", [](const DistanceRequest& r) { return unset_below_zero(r.minimum_clearance); })
      .def_readonly("max_pairs", &DistanceRequest::max_pairs);
}

// A witness and a measurement, the answer to a query.
void bind_measurements(py::module_& m) {
  py::class_<Witness>(m, "Witness", "A closest point: where it is, and the element of the input shape that holds it.")
      .def_property_readonly("point", [](const Witness& w) { return vec(w.point); }, "global coordinates")
      .def_readonly("face_id", &Witness::face_id, "FaceN of the input shape; 0 for a query point")
      .def_property_readonly("uv", [](const Witness& w) { return py::make_tuple(w.uv.x, w.uv.y); },
                             "the face's parameters, as Face.valueAt(u, v) takes them")
      .def_readonly("edge_id", &Witness::edge_id, "EdgeN when the point is on that edge, else 0")
      .def_readonly("t", &Witness::t, "its edge parameter, as Edge.valueAt(t) takes it")
      .def_readonly("vertex_id", &Witness::vertex_id, "VertexN when the point is that vertex, else 0")
      .def_property_readonly("seed", [](const Witness& w) { return py::make_tuple(w.face, w.st.x, w.st.y); },
                             "(model face, s, t): where a later query may start (Request's seed)");

  py::class_<brep::Measurement>(m, "Measurement",
                                "A certified distance query's answer: lower <= distance <= upper, the witnesses, the class.")
      .def_property_readonly("lower", [](const brep::Measurement& x) { return x.distance.lower; })
      .def_property_readonly("upper", [](const brep::Measurement& x) { return x.distance.upper; })
      .def_property_readonly("tolerance", [](const brep::Measurement& x) { return x.distance.tolerance; })
      .def_property_readonly("tolerance_reached", [](const brep::Measurement& x) { return x.distance.tolerance_reached; })
      .def_property_readonly("stop", [](const brep::Measurement& x) { return x.distance.stop; })
      .def_property_readonly("stop_reason", [](const brep::Measurement& x) { return x.distance.stop_reason(); })
      .def_property_readonly("decision", [](const brep::Measurement& x) { return x.distance.decision; })
      .def_property_readonly("theorem1_bound", [](const brep::Measurement& x) { return x.distance.theorem1_bound; })
      .def_property_readonly("theorem2_bound", [](const brep::Measurement& x) { return x.distance.theorem2_bound; })
      .def_property_readonly("witness1", [](const brep::Measurement& x) { return x.distance.w1; })
      .def_property_readonly("witness2", [](const brep::Measurement& x) { return x.distance.w2; })
      .def_property_readonly("status", [](const brep::Measurement& x) { return x.classification.status; })
      .def_property_readonly("overlap_volume", [](const brep::Measurement& x) {
        return unset_below_zero(x.classification.overlap_volume); })
      .def_property_readonly("overlap_problem", [](const brep::Measurement& x) { return x.classification.overlap_problem; },
                             "why the overlap volume asked for is missing (the Boolean failed or timed out); empty otherwise")
      .def_property_readonly("classified_by", [](const brep::Measurement& x) { return x.classification.by_core ? "core" : "occt"; },
                             "who decided the status: the core from the certified model, or OCCT (its Booleans)")
      .def_property_readonly("inner_point", [](const brep::Measurement& x) -> py::object {
        if (x.classification.depth < 0) return py::none();
        return vec(x.classification.inner_point); },
        "interference proven by the core: a point inside both, farther than inner_depth from both surfaces")
      .def_property_readonly("inner_depth", [](const brep::Measurement& x) { return unset_below_zero(x.classification.depth); })
      .def_property_readonly("depth", [](const brep::Measurement& x) -> py::object {
        if (!x.depth.interferes) return py::none();
        return py::make_tuple(x.depth.lower, x.depth.upper); },
        "(lower, upper): how far a must move along depth_direction to come free of b, certified; None unless asked "
        "for and interfering")
      .def_property_readonly("depth_direction", [](const brep::Measurement& x) { return vec(x.depth.direction); })
      .def_property_readonly("depth_reached", [](const brep::Measurement& x) { return x.depth.tolerance_reached; })
      .def_property_readonly("witness_offsets", [](const brep::Measurement& x) {
        return py::make_tuple(x.check.offset[0], x.check.offset[1]); })
      .def_property_readonly("warnings", [](const brep::Measurement& x) {
        std::vector<std::string> out;
        for (const brep::Warning& w : x.warnings) out.push_back(worded(w));
        return out; })
      .def_property_readonly("model_tolerance", [](const brep::Measurement& x) { return x.model_tolerance; },
                             "the shapes' own (OCCT) tolerance at the witnesses' elements, the larger of the two")
      .def_property_readonly("stats", [](const brep::Measurement& x) { return x.distance.stats; },
                             "time per stage, pairs per hierarchy level, candidate face pairs, device");
}

// A prepared body and how one is made from a BREP string or a file.
void bind_prepared(py::module_& m) {
  py::class_<PreparedShape, std::shared_ptr<PreparedShape>>(m, "Body", "A prepared body: grids, bounds, hierarchy and voxels on a compute device.")
      .def_property_readonly("summary", [](const PreparedShape& p) { return summarize(*p.body); })
      .def("set_placement", [](PreparedShape& p, const std::array<double, 12>& motion) { set_placement(*p.body, motion); },
           py::arg("motion"), "Refits the boxes for x' = R x + t: R row-major (9 numbers), then t (3).")
      .def_property_readonly("local_box", [](const PreparedShape& p) -> py::object {
            Vec3 lo, hi;
            if (!brep::holding_box(p.shape, lo, hi)) return py::none();
            return py::make_tuple(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
          }, "(xmin, ymin, zmin, xmax, ymax, zmax): a box holding the shape in its own frame, before set_placement")
      .def("__repr__", [](const PreparedShape& p) {
        const BodySummary s = summarize(*p.body);
        return "<clearance.Body " + std::to_string(s.faces) + " faces, " + std::to_string(s.cells) + " cells (" +
               std::to_string(s.boundary_cells) + " boundary), " + std::to_string(s.memory_bytes >> 10) + " KiB on " +
               s.device + ">";
      });
  m.def("prepare_brep", [](const std::string& brep, const py::dict& o) { return prepare_shape(brep::read_brep_string(brep), o); },
        py::arg("brep"), py::arg("options") = py::dict());
  m.def("prepare_file", [](const std::string& path, const py::dict& o) { return prepare_shape(brep::read_shape_file(path), o); },
        py::arg("path"), py::arg("options") = py::dict());
}

// Shapes read, not yet prepared: reading files, solids and their names.
void bind_shapes(py::module_& m) {
  py::class_<TopoDS_Shape>(m, "Shape", "An OCCT shape read from a file or a BREP string, not yet prepared.")
      .def_property_readonly("box", [](const TopoDS_Shape& s) -> py::object {
            Vec3 lo, hi;
            if (!brep::holding_box(s, lo, hi)) return py::none();
            return py::make_tuple(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
          }, "(xmin, ymin, zmin, xmax, ymax, zmax): a box that holds the whole shape, or None")
      .def("prepare", [](const TopoDS_Shape& s, const py::dict& o) { return prepare_shape(s, o); },
           py::arg("options") = py::dict(), "The prepared body (see prepare_brep).")
      .def("to_brep", [](const TopoDS_Shape& s) {
            std::ostringstream out;
            BRepTools::Write(s, out);
            return out.str();
          }, "The shape as a BREP string (what read_brep reads back): to send it to another process.")
      .def(py::pickle([](const TopoDS_Shape& s) {  // a shape travels as its BREP text (a Dask worker's part)
            std::ostringstream out;
            BRepTools::Write(s, out);
            return py::make_tuple(out.str());
          }, [](const py::tuple& t) { return brep::read_brep_string(t[0].cast<std::string>()); }))
      .def("tessellate", [](const TopoDS_Shape& s, double deflection) {
            brep::Mesh mesh;
            {
              py::gil_scoped_release release;
              mesh = brep::tessellate(s, deflection);
            }
            py::list points, triangles;
            for (const Vec3& p : mesh.points) points.append(py::make_tuple(p.x, p.y, p.z));
            for (const auto& t : mesh.triangles) triangles.append(py::make_tuple(t[0], t[1], t[2]));
            return py::make_tuple(points, triangles);
          }, py::arg("relative_deflection") = 1e-3,
          "(points, triangles): a triangle mesh for pictures (deflection relative to the box diagonal); not certified.");
  m.def("common_piece", [](const TopoDS_Shape& a, const std::array<double, 12>& ma, const TopoDS_Shape& b,
                           const std::array<double, 12>& mb, double fuzzy, double seconds) {
        brep::CommonPiece piece;
        {
          py::gil_scoped_release release;
          piece = brep::common_piece(a, ma, b, mb, fuzzy, seconds);
        }
        py::list points, triangles;
        for (const Vec3& p : piece.mesh.points) points.append(py::make_tuple(p.x, p.y, p.z));
        for (const auto& t : piece.mesh.triangles) triangles.append(py::make_tuple(t[0], t[1], t[2]));
        return py::make_tuple(points, triangles, unset_below_zero(piece.volume), piece.problem);
      }, py::arg("a"), py::arg("motion_a"), py::arg("b"), py::arg("motion_b"), py::arg("fuzzy"), py::arg("seconds") = 30.0,
      "(points, triangles, volume, problem): the common solid of a and b placed by their motions (OCCT's Boolean "
      "common, fuzzy, stopped after `seconds`), meshed for pictures; volume None and problem set when it fails.");
  m.def("read_brep", [](const std::string& brep) { return brep::read_brep_string(brep); }, py::arg("brep"));
  m.def("read_file", [](const std::string& path) { return brep::read_shape_file(path); }, py::arg("path"),
        "The whole shape of a STEP, IGES or BREP file.");
  m.def("read_solids_file", [](const std::string& path) { return brep::solids_of(brep::read_shape_file(path)); },
        py::arg("path"), "The solids of a STEP, IGES or BREP file, in file order.");
  m.def("read_named_solids_file", [](const std::string& path) {
        py::list out;
        for (const brep::NamedSolid& s : brep::read_named_solids_file(path))
          out.append(py::make_tuple(s.name, s.shape, s.placement, s.instance_of));
        return out;
      }, py::arg("path"),
      "(name, Shape in its own frame, placement: 12 numbers, index of the first solid that is the same shape) of "
      "every solid of a file: STEP product paths ('as1/rod-assembly/nut[1]'), else 'SolidN'.");
}

// The distance queries (the GIL released while they run).
void bind_queries(py::module_& m) {
  m.def("distance", [](const std::shared_ptr<PreparedShape>& a, const std::shared_ptr<PreparedShape>& b,
                       const DistanceRequest& request, bool volume, bool depth, std::array<double, 3> direction) {
        py::gil_scoped_release release;
        const Vec3 u{direction[0], direction[1], direction[2]};
        return brep::measure(*a, *b, request, volume, depth ? &u : nullptr);
      }, py::arg("a"), py::arg("b"), py::arg("request") = DistanceRequest{}, py::arg("overlap_volume") = false,
      py::arg("depth") = false, py::arg("depth_direction") = std::array<double, 3>{0, 0, 0},
      "depth: for interfering solids, the certified translation depth along depth_direction (zero: the axis along "
      "which their boxes part soonest)");
  m.def("distance_point", [](const std::array<double, 3>& p, const std::shared_ptr<PreparedShape>& b,
                             const DistanceRequest& request) {
        py::gil_scoped_release release;
        return brep::measure(Vec3{p[0], p[1], p[2]}, *b, request);
      }, py::arg("point"), py::arg("b"), py::arg("request") = DistanceRequest{});
}

// What a shape holds, and the devices there are.
void bind_descriptions(py::module_& m) {
  m.def("describe_brep", [](const std::string& brep) { return model_summary(brep::model_from_shape(brep::read_brep_string(brep))); },
        py::arg("brep"), "Per-face summary of a shape given as a BREP string.");
  m.def("describe_file", [](const std::string& path) { return model_summary(brep::model_from_shape(brep::read_shape_file(path))); },
        py::arg("path"), "Per-face summary of a STEP, IGES or BREP file.");
  m.def("devices", [] {
        const DeviceReport r = list_devices();
        py::list devices;
        for (const DeviceInfo& d : r.devices) {
          py::dict x;
          x["platform"] = d.platform; x["name"] = d.name; x["type"] = d.type; x["version"] = d.version;
          devices.append(x);
        }
        return py::make_tuple(devices, r.notice);
      },
      "(devices, notice): OpenCL devices found, then the CPU backend; notice says why no OpenCL device is listed.");
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Clearance core: B-rep to trimmed NURBS, certified distance queries.";
  m.attr("__version__") = kVersion;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<DeviceError>(m, "DeviceError", PyExc_RuntimeError);

  bind_words(m);
  bind_stats(m);
  bind_bodies(m);
  bind_requests(m);
  bind_measurements(m);
  bind_prepared(m);
  bind_shapes(m);
  bind_queries(m);
  bind_descriptions(m);
}
