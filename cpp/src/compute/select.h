// Which backend computes: a request string from the caller (a setting), else
// the CLEARANCE_DEVICE environment variable, else the default.
//   ""/"default"  PoCL's CPU device if present, else the first OpenCL device, else the CPU backend
//   "cpu"         the CPU backend (C++ threads)
//   "opencl"      the first OpenCL device
//   "opencl:N"    the N-th OpenCL device, in clearance.devices() order (0-based)
//   other text    the first OpenCL device whose "platform: name" contains it
// Backends are made once per process and device: programs build once.
#pragma once

#include <memory>
#include <string>

#include "clearance/errors.h"
#include "compute/backend.h"

namespace clearance::compute {

// Throws DeviceError when an explicit request names no usable device. The
// default falls back to the CPU backend and says why, once, on stderr.
std::shared_ptr<Backend> select_backend(const std::string& request = "");

// The CPU backend, looked up once per process: levels and refits too small for a
// device launch run there whatever the bodies' device (select_backend takes a lock).
std::shared_ptr<Backend> host_backend();

// The default device failed (no platform, a build failure, out of memory, a
// fault mid-query): says why on stderr and returns the CPU backend.
std::shared_ptr<Backend> fall_back_to_cpu_backend(const std::string& why);

// Runs `work`; after a device fault, once more when `move_to_cpu(why)` says the work
// now runs on the CPU backend (what was made for the default device), and otherwise
// the fault is the caller's (a device asked for by name). The same element functions
// give the same answers there.
template <class Work, class MoveToCpu>
auto retry_on_cpu(Work&& work, MoveToCpu&& move_to_cpu) -> decltype(work()) {
  try {
    return work();
  } catch (const DeviceError& e) {
    if (!move_to_cpu(e.what())) throw;
    return work();
  }
}

}  // namespace clearance::compute
