#include "clearance/devices.h"

#include <thread>

#ifdef CLEARANCE_HAVE_OPENCL
#include "compute/opencl/cl_devices.h"
#endif

namespace clearance {

DeviceReport list_devices() {
  DeviceReport r;
#ifdef CLEARANCE_HAVE_OPENCL
  for (const compute::ClDevice& d : compute::cl_devices(r.notice))
    r.devices.push_back({d.platform_name, d.name, d.type, d.version});
#else
  r.notice = "built without OpenCL";
#endif
  r.devices.push_back({"CPU backend", std::to_string(std::thread::hardware_concurrency()) + " threads",
                       "threads", ""});
  return r;
}

}  // namespace clearance
