// clearance._core: conversions and .def lines only. Shapes arrive as BREP
// strings (Part.Shape.exportBrepToString()) or file paths.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "brep/model_from_shape.h"
#include "brep/read_shape.h"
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
  d["name"] = "Face" + std::to_string(f.id);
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
  for (const FaceIssue& f : m.failed) {
    py::dict d;
    d["id"] = f.id;
    d["name"] = "Face" + std::to_string(f.id);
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

std::shared_ptr<Body> prepare_model(Model m, const py::dict& options) {
  const PrepareOptions o = options_from(options);
  py::gil_scoped_release release;  // preparation runs without holding Python up
  return prepare(std::move(m), o);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Clearance core: B-rep to trimmed NURBS, certified distance queries.";
  m.attr("__version__") = kVersion;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<DeviceError>(m, "DeviceError", PyExc_RuntimeError);

  py::class_<Body, std::shared_ptr<Body>>(m, "Body", "A prepared body: grids, bounds, hierarchy and voxels on a compute device.")
      .def_property_readonly("summary", [](const Body& b) { return body_summary(summarize(b)); })
      .def("set_placement", [](Body& b, const std::array<double, 12>& motion) { set_placement(b, motion); },
           py::arg("motion"), "Refits the boxes for x' = R x + t: R row-major (9 numbers), then t (3).")
      .def("__repr__", [](const Body& b) {
        const BodySummary& s = b.summary;
        return "<clearance.Body " + std::to_string(s.faces) + " faces, " + std::to_string(s.cells) + " cells (" +
               std::to_string(s.boundary_cells) + " boundary), " + std::to_string(s.memory_bytes >> 10) + " KiB on " +
               s.device + ">";
      });
  m.def("prepare_brep", [](const std::string& brep, const py::dict& o) { return prepare_model(brep::model_from_shape(brep::read_brep_string(brep)), o); },
        py::arg("brep"), py::arg("options") = py::dict());
  m.def("prepare_file", [](const std::string& path, const py::dict& o) { return prepare_model(brep::model_from_shape(brep::read_shape_file(path)), o); },
        py::arg("path"), py::arg("options") = py::dict());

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
