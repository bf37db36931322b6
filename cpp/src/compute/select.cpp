#include "compute/select.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include "clearance/errors.h"

#ifdef CLEARANCE_HAVE_OPENCL
#include "compute/opencl/cl_handle.h"
#include "compute/opencl/cl_devices.h"
#include "compute/opencl/opencl_backend.h"
#endif

namespace clearance::compute {

namespace {

#ifndef CLEARANCE_HAVE_OPENCL
struct ClDevice {  // stands in for the OpenCL enumeration in a build without OpenCL
  std::string label() const { return {}; }
};
std::vector<ClDevice> cl_devices(std::string& why_none) {
  why_none = "built without OpenCL";
  return {};
}
#endif

std::shared_ptr<Backend> make(const ClDevice& c) {
#ifdef CLEARANCE_HAVE_OPENCL
  return make_opencl_backend(c.platform, c.device);
#else
  (void)c;
  return nullptr;
#endif
}

void say_cpu_fallback(const std::string& why) {
  std::fprintf(stderr, "clearance: %s; using the CPU backend\n", why.c_str());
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

  // One CPU backend per process, asked for or fallen back to: a body on it and the
  // host's small launches (host_backend) share it.
  auto cpu = [&] {
    std::shared_ptr<Backend>& c = made["cpu"];
    if (!c) c = make_cpu_backend();
    return c;
  };
  std::shared_ptr<Backend> backend;
  if (request == "cpu") {
    backend = cpu();
  } else {
    std::string why;
    const std::vector<ClDevice> devices = cl_devices(why);
    const ClDevice* pick = nullptr;
    if (request.empty()) {
      for (const ClDevice& c : devices)
        if (!pick && c.label().find("Portable Computing Language") != std::string::npos) pick = &c;
      if (!pick && !devices.empty()) pick = &devices.front();
    } else if (request == "opencl") {
      if (!devices.empty()) pick = &devices.front();
    } else if (request.rfind("opencl:", 0) == 0) {
      const size_t n = std::strtoul(request.c_str() + 7, nullptr, 10);
      if (n < devices.size()) pick = &devices[n];
    } else {
      for (const ClDevice& c : devices)
        if (!pick && c.label().find(request) != std::string::npos) pick = &c;
    }
    if (!request.empty() && !pick) {
      std::string known = why.empty() ? "" : " (" + why + ")";
      for (const ClDevice& c : devices) known += "\n  " + c.label();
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
      say_cpu_fallback(why);
      backend = cpu();  // not select_backend("cpu"): the lock is held
    }
  }
  made[request] = backend;
  return backend;
}

std::shared_ptr<Backend> host_backend() {
  static const std::shared_ptr<Backend> host = select_backend("cpu");
  return host;
}

std::shared_ptr<Backend> fall_back_to_cpu_backend(const std::string& why) {
  say_cpu_fallback(why);
  return select_backend("cpu");
}

}  // namespace clearance::compute
