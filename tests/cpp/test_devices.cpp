// Device discovery always lists the CPU backend, and explains a missing OpenCL device.
#include <gtest/gtest.h>

#include "clearance/devices.h"

namespace clearance::test {

TEST(Devices, CpuBackendIsAlwaysListedLast) {
  const DeviceReport r = list_devices();
  ASSERT_FALSE(r.devices.empty());
  EXPECT_EQ(r.devices.back().platform, "CPU backend");
  if (r.devices.size() == 1) {
    EXPECT_FALSE(r.notice.empty()) << "no OpenCL device and no reason given";
  }
  for (size_t i = 0; i + 1 < r.devices.size(); ++i) EXPECT_FALSE(r.devices[i].name.empty());
}

}  // namespace clearance::test
