#include "compute/opencl/cl_devices.h"

namespace clearance::compute {

namespace {
template <class Handle, class Info, class Query>
std::string info_string(Handle h, Info what, Query query) {
  size_t n = 0;
  if (query(h, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::string s(n, '\0');
  if (query(h, what, n, s.data(), nullptr) != CL_SUCCESS) return {};
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}
}  // namespace

std::string cl_platform_string(cl_platform_id p, cl_platform_info what) { return info_string(p, what, clGetPlatformInfo); }
std::string cl_device_string(cl_device_id d, cl_device_info what) { return info_string(d, what, clGetDeviceInfo); }

std::vector<ClDevice> cl_devices(std::string& why_none) {
  std::vector<ClDevice> out;
  cl_uint np = 0;
  const cl_int err = clGetPlatformIDs(0, nullptr, &np);
  if (err != CL_SUCCESS || np == 0) {
    why_none = "no OpenCL platform found (clGetPlatformIDs returned " + std::to_string(err) +
               "); install an OpenCL driver such as pocl-opencl-icd";
    return out;
  }
  std::vector<cl_platform_id> ps(np);
  clGetPlatformIDs(np, ps.data(), nullptr);
  for (cl_platform_id p : ps) {
    cl_uint nd = 0;
    if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &nd) != CL_SUCCESS || nd == 0) continue;
    std::vector<cl_device_id> ds(nd);
    clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, nd, ds.data(), nullptr);
    for (cl_device_id d : ds) {
      cl_device_type t = 0;
      clGetDeviceInfo(d, CL_DEVICE_TYPE, sizeof t, &t, nullptr);
      out.push_back({p, d, cl_platform_string(p, CL_PLATFORM_NAME), cl_device_string(d, CL_DEVICE_NAME),
                     (t & CL_DEVICE_TYPE_GPU) ? "gpu" : (t & CL_DEVICE_TYPE_CPU) ? "cpu" : "accelerator",
                     cl_device_string(d, CL_DEVICE_VERSION)});
    }
  }
  if (out.empty()) why_none = "OpenCL platforms found, but none has a device";
  return out;
}

}  // namespace clearance::compute
