// clearance._core: conversions and .def lines only. Shapes arrive as BREP
// strings (Part.Shape.exportBrepToString()) or file paths.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "brep/model_from_shape.h"
#include "brep/read_shape.h"
#include "clearance/devices.h"
#include "clearance/errors.h"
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

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Clearance core: B-rep to trimmed NURBS, certified distance queries.";
  m.attr("__version__") = kVersion;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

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
