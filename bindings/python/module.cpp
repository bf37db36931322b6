// clearance._core: conversions and .def lines only. Shapes arrive as BREP
// strings (Part.Shape.exportBrepToString()) or file paths.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <TopExp_Explorer.hxx>

#include "brep/holding_box.h"
#include "brep/measure.h"
#include "brep/model_from_shape.h"
#include "clearance/distance.h"
#include "brep/read_shape.h"
#include "brep/tessellate.h"
#include "clearance/body.h"
#include "clearance/devices.h"
#include "clearance/errors.h"
#include "clearance/version.h"
#include "query/body.h"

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

py::dict body_summary(const BodySummary& s) {
  py::dict t;
  t["plan"] = s.times.plan; t["grid"] = s.times.grid; t["classify"] = s.times.classify;
  t["leaves"] = s.times.leaves; t["hierarchy"] = s.times.hierarchy; t["voxels"] = s.times.voxels;
  t["resident"] = s.times.resident; t["total"] = s.times.total;
  py::dict d;
  d["faces"] = s.faces; d["cells"] = s.cells; d["inside_cells"] = s.inside_cells;
  d["boundary_cells"] = s.boundary_cells; d["outside_cells"] = s.outside_cells; d["nodes"] = s.nodes;
  d["grid_points"] = s.grid_points; d["occupied_voxels"] = s.occupied_voxels; d["memory_bytes"] = s.memory_bytes;
  d["deviation_target"] = s.deviation_target; d["max_k_dist"] = s.max_k_dist; d["device"] = s.device;
  d["times"] = t;
  return d;
}

using brep::PreparedShape;

std::shared_ptr<PreparedShape> prepare_shape(const TopoDS_Shape& shape, const py::dict& options) {
  const PrepareOptions o = options_from(options);
  py::gil_scoped_release release;  // preparation runs without holding Python up
  return brep::prepare_shape(shape, o);
}

DistanceRequest request_from(const py::dict& d) {
  DistanceRequest r;
  if (d.contains("tolerance") && !d["tolerance"].is_none()) r.tolerance = d["tolerance"].cast<double>();
  if (d.contains("relative_tolerance") && !d["relative_tolerance"].is_none())
    r.relative_tolerance = d["relative_tolerance"].cast<double>();
  if (d.contains("time_limit") && !d["time_limit"].is_none()) r.time_limit = d["time_limit"].cast<double>();
  if (d.contains("minimum_clearance") && !d["minimum_clearance"].is_none())
    r.minimum_clearance = d["minimum_clearance"].cast<double>();
  if (d.contains("max_pairs") && !d["max_pairs"].is_none()) r.max_pairs = d["max_pairs"].cast<long>();
  if (d.contains("memory_budget_mb") && !d["memory_budget_mb"].is_none())
    r.memory_budget = d["memory_budget_mb"].cast<double>() * (1 << 20);
  if (d.contains("cancel") && !d["cancel"].is_none()) {
    // Called between rounds with the GIL released around the query: take it back for the call.
    py::function f = d["cancel"].cast<py::function>();
    r.cancelled = [f]() {
      py::gil_scoped_acquire gil;
      return f().cast<bool>();
    };
  }
  return r;
}

py::tuple vec(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

py::dict result_dict(const brep::Measurement& m) {
  const DistanceResult& r = m.distance;
  const brep::Classification& c = m.classification;
  py::dict st;
  st["pairs_per_level"] = r.stats.pairs_per_level;
  st["leaf_pairs"] = r.stats.leaf_pairs;
  st["candidate_face_pairs"] = r.stats.candidate_face_pairs;
  st["refinement_rounds"] = r.stats.refinements;
  st["time_voxels"] = r.stats.t_voxels;
  st["time_traverse"] = r.stats.t_traverse;
  st["time_refine"] = r.stats.t_refine;
  st["time_polish"] = r.stats.t_polish;
  st["time_total"] = r.stats.t_total;
  st["device"] = r.stats.device;
  py::dict d;
  d["lower"] = r.lower; d["upper"] = r.upper; d["tolerance"] = r.tolerance;
  d["tolerance_reached"] = r.tolerance_reached; d["stop_reason"] = r.stop_reason;
  d["decision"] = r.decision > 0 ? py::cast("pass") : r.decision < 0 ? py::cast("fail") : py::none();
  d["theorem1_bound"] = r.theorem1_bound; d["theorem2_bound"] = r.theorem2_bound;
  d["point1"] = vec(r.w1.point); d["point2"] = vec(r.w2.point);
  d["face1"] = r.w1.face_id; d["face2"] = r.w2.face_id;
  d["edge1"] = r.w1.edge_id; d["edge2"] = r.w2.edge_id;
  d["vertex1"] = r.w1.vertex_id; d["vertex2"] = r.w2.vertex_id;
  d["t1"] = r.w1.t; d["t2"] = r.w2.t;
  d["uv1"] = py::make_tuple(r.w1.uv.x, r.w1.uv.y); d["uv2"] = py::make_tuple(r.w2.uv.x, r.w2.uv.y);
  d["status"] = c.status;
  d["overlap_volume"] = c.overlap_volume >= 0 ? py::cast(c.overlap_volume) : py::none();
  d["stats"] = st;
  d["witness_offsets"] = py::make_tuple(m.check.offset[0], m.check.offset[1]);
  d["warnings"] = m.warnings;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Clearance core: B-rep to trimmed NURBS, certified distance queries.";
  m.attr("__version__") = kVersion;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<DeviceError>(m, "DeviceError", PyExc_RuntimeError);

  py::class_<PreparedShape, std::shared_ptr<PreparedShape>>(m, "Body", "A prepared body: grids, bounds, hierarchy and voxels on a compute device.")
      .def_property_readonly("summary", [](const PreparedShape& p) { return body_summary(summarize(*p.body)); })
      .def("set_placement", [](PreparedShape& p, const std::array<double, 12>& motion) { set_placement(*p.body, motion); },
           py::arg("motion"), "Refits the boxes for x' = R x + t: R row-major (9 numbers), then t (3).")
      .def("__repr__", [](const PreparedShape& p) {
        const BodySummary& s = p.body->summary;
        return "<clearance.Body " + std::to_string(s.faces) + " faces, " + std::to_string(s.cells) + " cells (" +
               std::to_string(s.boundary_cells) + " boundary), " + std::to_string(s.memory_bytes >> 10) + " KiB on " +
               s.device + ">";
      });
  m.def("prepare_brep", [](const std::string& brep, const py::dict& o) { return prepare_shape(brep::read_brep_string(brep), o); },
        py::arg("brep"), py::arg("options") = py::dict());
  m.def("prepare_file", [](const std::string& path, const py::dict& o) { return prepare_shape(brep::read_shape_file(path), o); },
        py::arg("path"), py::arg("options") = py::dict());
  py::class_<TopoDS_Shape>(m, "Shape", "An OCCT shape read from a file or a BREP string, not yet prepared.")
      .def_property_readonly("box", [](const TopoDS_Shape& s) -> py::object {
            Vec3 lo, hi;
            if (!brep::holding_box(s, lo, hi)) return py::none();
            return py::make_tuple(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
          }, "(xmin, ymin, zmin, xmax, ymax, zmax): a box that holds the whole shape, or None")
      .def("prepare", [](const TopoDS_Shape& s, const py::dict& o) { return prepare_shape(s, o); },
           py::arg("options") = py::dict(), "The prepared body (see prepare_brep).")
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
  m.def("read_brep", [](const std::string& brep) { return brep::read_brep_string(brep); }, py::arg("brep"));
  m.def("read_file", [](const std::string& path) { return brep::read_shape_file(path); }, py::arg("path"),
        "The whole shape of a STEP, IGES or BREP file.");
  m.def("read_solids_file", [](const std::string& path) {
        std::vector<TopoDS_Shape> out;
        const TopoDS_Shape s = brep::read_shape_file(path);
        for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) out.push_back(e.Current());
        return out;
      }, py::arg("path"), "The solids of a STEP, IGES or BREP file, in file order.");
  m.def("solid_count_file", [](const std::string& path) {
        int n = 0;
        for (TopExp_Explorer e(brep::read_shape_file(path), TopAbs_SOLID); e.More(); e.Next()) ++n;
        return n;
      }, py::arg("path"));
  m.def("prepare_solids_file", [](const std::string& path, const py::dict& o) {
        std::vector<std::shared_ptr<PreparedShape>> out;
        for (TopExp_Explorer e(brep::read_shape_file(path), TopAbs_SOLID); e.More(); e.Next()) out.push_back(prepare_shape(e.Current(), o));
        return out;
      }, py::arg("path"), py::arg("options") = py::dict(), "One prepared body per solid of the file.");
  m.def("distance", [](const std::shared_ptr<PreparedShape>& a, const std::shared_ptr<PreparedShape>& b, const py::dict& req, bool volume) {
        const DistanceRequest rq = request_from(req);  // reads Python objects: before the GIL goes
        brep::Measurement r;
        {
          py::gil_scoped_release release;
          r = brep::measure(*a, *b, rq, volume);
        }
        return result_dict(r);
      }, py::arg("a"), py::arg("b"), py::arg("request") = py::dict(), py::arg("overlap_volume") = false);
  m.def("distance_point", [](const std::array<double, 3>& p, const std::shared_ptr<PreparedShape>& b, const py::dict& req) {
        const DistanceRequest rq = request_from(req);  // reads Python objects: before the GIL goes
        brep::Measurement r;
        {
          py::gil_scoped_release release;
          r = brep::measure(Vec3{p[0], p[1], p[2]}, *b, rq);
        }
        return result_dict(r);
      }, py::arg("point"), py::arg("b"), py::arg("request") = py::dict());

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
