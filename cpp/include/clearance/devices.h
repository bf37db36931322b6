// Compute devices this process can use: the OpenCL devices found through the
// ICD loader, and the CPU backend that is always there.
#pragma once

#include <string>
#include <vector>

namespace clearance {

// What runs a body's element functions: the C++ thread backend, or an OpenCL device
// (PoCL on the CPU, or a GPU). The answers are the same on both.
enum class BackendKind { cpu, opencl };

struct DeviceInfo {
  std::string platform;  // OpenCL platform name, or "CPU backend"
  std::string name;      // device name
  std::string type;      // "cpu", "gpu", "accelerator", "threads"
  std::string version;   // OpenCL version string of the device
};

struct DeviceReport {
  std::vector<DeviceInfo> devices;  // OpenCL devices first, the CPU backend last
  std::string notice;               // why no OpenCL device is listed, when none is
};

DeviceReport list_devices();

}  // namespace clearance
