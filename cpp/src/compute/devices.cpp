#include "clearance/devices.h"

#include <thread>

#ifdef CLEARANCE_HAVE_OPENCL
#include <CL/cl.h>
#endif

namespace clearance {

#ifdef CLEARANCE_HAVE_OPENCL
namespace {
std::string platform_string(cl_platform_id p, cl_platform_info what) {
  size_t n = 0;
  if (clGetPlatformInfo(p, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::string s(n, '\0');
  clGetPlatformInfo(p, what, n, s.data(), nullptr);
  s.resize(n - 1);
  return s;
}
std::string device_string(cl_device_id d, cl_device_info what) {
  size_t n = 0;
  if (clGetDeviceInfo(d, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::string s(n, '\0');
  clGetDeviceInfo(d, what, n, s.data(), nullptr);
  s.resize(n - 1);
  return s;
}
}  // namespace
#endif

DeviceReport list_devices() {
  DeviceReport r;
#ifdef CLEARANCE_HAVE_OPENCL
  cl_uint np = 0;
  const cl_int err = clGetPlatformIDs(0, nullptr, &np);
  if (err != CL_SUCCESS || np == 0) {
    r.notice = "no OpenCL platform found (clGetPlatformIDs returned " + std::to_string(err) +
               "); install an OpenCL driver such as pocl-opencl-icd";
  } else {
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
        r.devices.push_back({platform_string(p, CL_PLATFORM_NAME), device_string(d, CL_DEVICE_NAME),
                             (t & CL_DEVICE_TYPE_GPU) ? "gpu" : (t & CL_DEVICE_TYPE_CPU) ? "cpu" : "accelerator",
                             device_string(d, CL_DEVICE_VERSION)});
      }
    }
    if (r.devices.empty()) r.notice = "OpenCL platforms found, but none has a device";
  }
#else
  r.notice = "built without OpenCL";
#endif
  r.devices.push_back({"CPU backend", std::to_string(std::thread::hardware_concurrency()) + " threads",
                       "threads", ""});
  return r;
}

}  // namespace clearance
