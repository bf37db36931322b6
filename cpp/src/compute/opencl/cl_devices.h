// The OpenCL devices this process can see, enumerated once in one place for
// the device list (clearance.devices()), the selection and the backend's name.
#pragma once

#include <CL/cl.h>

#include <string>
#include <vector>

namespace clearance::compute {

struct ClDevice {
  cl_platform_id platform;
  cl_device_id device;
  std::string platform_name, name, type, version;  // type: "cpu", "gpu", "accelerator"
  std::string label() const { return platform_name + ": " + name; }
};

// Every device of every platform, in platform order; empty with the reason in `why_none`.
std::vector<ClDevice> cl_devices(std::string& why_none);

// A string property; empty when the query fails.
std::string cl_platform_string(cl_platform_id p, cl_platform_info what);
std::string cl_device_string(cl_device_id d, cl_device_info what);

}  // namespace clearance::compute
