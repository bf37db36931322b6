// RAII for OpenCL objects and checked calls: an error names the call that failed.
#pragma once

#include <CL/cl.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "clearance/errors.h"

namespace clearance::compute {

const char* cl_error_name(cl_int err);

inline void check(cl_int err, const char* call) {
  if (err != CL_SUCCESS)
    throw DeviceError(std::string("OpenCL: ") + call + " failed: " + cl_error_name(err) + " (" + std::to_string(err) + ")");
}

// Owns one reference to an OpenCL object; Release is the matching clRelease* function.
template <class T, cl_int (*Release)(T)>
class ClHandle {
 public:
  ClHandle() = default;
  explicit ClHandle(T h) : h_(h) {}
  ClHandle(const ClHandle&) = delete;
  ClHandle& operator=(const ClHandle&) = delete;
  ClHandle(ClHandle&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  ClHandle& operator=(ClHandle&& o) noexcept {
    if (this != &o) { reset(); h_ = std::exchange(o.h_, nullptr); }
    return *this;
  }
  ~ClHandle() { reset(); }
  void reset() {
    if (h_) Release(h_);
    h_ = nullptr;
  }
  T get() const { return h_; }
  explicit operator bool() const { return h_ != nullptr; }

 private:
  T h_ = nullptr;
};

using ClContext = ClHandle<cl_context, clReleaseContext>;
using ClQueue = ClHandle<cl_command_queue, clReleaseCommandQueue>;
using ClProgram = ClHandle<cl_program, clReleaseProgram>;
using ClKernel = ClHandle<cl_kernel, clReleaseKernel>;
using ClMem = ClHandle<cl_mem, clReleaseMemObject>;

}  // namespace clearance::compute
