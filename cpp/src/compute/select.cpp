#include "compute/select.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include "clearance/errors.h"

#ifdef CLEARANCE_HAVE_OPENCL
#include "compute/opencl/cl_handle.h"
#include "compute/opencl/opencl_backend.h"
#endif

namespace clearance::compute {

namespace {

struct Candidate {
  std::string label;  // "platform: device"
#ifdef CLEARANCE_HAVE_OPENCL
  cl_platform_id platform;
  cl_device_id device;
#endif
};

std::vector<Candidate> opencl_devices(std::string& why_none) {
  std::vector<Candidate> out;
#ifdef CLEARANCE_HAVE_OPENCL
  cl_uint np = 0;
  if (clGetPlatformIDs(0, nullptr, &np) != CL_SUCCESS || np == 0) {
    why_none = "no OpenCL platform found";
    return out;
  }
  std::vector<cl_platform_id> ps(np);
  clGetPlatformIDs(np, ps.data(), nullptr);
  for (cl_platform_id p : ps) {
    char pname[256] = {0};
    clGetPlatformInfo(p, CL_PLATFORM_NAME, sizeof pname - 1, pname, nullptr);
    cl_uint nd = 0;
    if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &nd) != CL_SUCCESS || nd == 0) continue;
    std::vector<cl_device_id> ds(nd);
    clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, nd, ds.data(), nullptr);
    for (cl_device_id d : ds) {
      char dname[256] = {0};
      clGetDeviceInfo(d, CL_DEVICE_NAME, sizeof dname - 1, dname, nullptr);
      out.push_back({std::string(pname) + ": " + dname, p, d});
    }
  }
  if (out.empty()) why_none = "OpenCL platforms found, but no device";
#else
  why_none = "built without OpenCL";
#endif
  return out;
}

std::shared_ptr<Backend> make(const Candidate& c) {
#ifdef CLEARANCE_HAVE_OPENCL
  return make_opencl_backend(c.platform, c.device);
#else
  (void)c;
  return nullptr;
#endif
}

}  // namespace

std::shared_ptr<Backend> select_backend(const std::string& asked) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<Backend>> made;
  std::lock_guard<std::mutex> lock(mutex);

  std::string request = asked;
  if (request.empty()) {
    const char* env = std::getenv("CLEARANCE_DEVICE");
    request = env ? env : "";
  }
  if (request == "default") request.clear();
  auto it = made.find(request);
  if (it != made.end()) return it->second;

  std::shared_ptr<Backend> backend;
  if (request == "cpu") {
    backend = make_cpu_backend();
  } else {
    std::string why;
    const std::vector<Candidate> devices = opencl_devices(why);
    const Candidate* pick = nullptr;
    if (request.empty()) {
      for (const Candidate& c : devices)
        if (!pick && c.label.find("Portable Computing Language") != std::string::npos) pick = &c;
      if (!pick && !devices.empty()) pick = &devices.front();
    } else if (request == "opencl") {
      if (!devices.empty()) pick = &devices.front();
    } else if (request.rfind("opencl:", 0) == 0) {
      const size_t n = std::strtoul(request.c_str() + 7, nullptr, 10);
      if (n < devices.size()) pick = &devices[n];
    } else {
      for (const Candidate& c : devices)
        if (!pick && c.label.find(request) != std::string::npos) pick = &c;
    }
    if (!request.empty() && !pick) {
      std::string known = why.empty() ? "" : " (" + why + ")";
      for (const Candidate& c : devices) known += "\n  " + c.label;
      throw DeviceError("no OpenCL device matches '" + request + "'; devices:" + (known.empty() ? " none" : known) +
                        "\n  or 'cpu' for the CPU backend");
    }
    if (pick) {
      try {
        backend = make(*pick);
      } catch (const DeviceError& e) {
        if (!request.empty()) throw;
        why = e.what();
      }
    }
    if (!backend) {
      std::fprintf(stderr, "clearance: %s; using the CPU backend\n", why.c_str());
      backend = make_cpu_backend();
    }
  }
  made[request] = backend;
  return backend;
}

}  // namespace clearance::compute
