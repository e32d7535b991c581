// Enumerates OpenCL platforms and devices and picks the one DeviceOptions asks for.
// Default: the first GPU on any platform, else the first device (PoCL's CPU device in development).
#pragma once

#include <CL/opencl.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "btfcut/errors.h"
#include "btfcut/opencl/device_options.h"

namespace btf::opencl {

// What we log about a device and what identifies it in the program cache key.
struct DeviceInfo {
  std::size_t platformIndex = 0;
  std::size_t deviceIndex = 0;  // within its platform
  std::string platformName;
  std::string platformVersion;
  std::string deviceName;
  std::string deviceVendor;
  std::string driverVersion;
  std::string deviceVersion;   // "OpenCL 3.0 ..."
  std::string openclCVersion;  // "OpenCL C 1.2 ..."
  DeviceType type = DeviceType::kAny;
  std::uint32_t computeUnits = 0;
  std::uint64_t globalMemoryBytes = 0;
  std::size_t maxWorkGroupSize = 0;
  bool doubles = false;  // cl_khr_fp64 / CL_DEVICE_DOUBLE_FP_CONFIG

  // One line: "platform 0 'X', device 0 'Y' (CPU), driver 3.1, OpenCL C 1.2, 16 compute units, 62.7
  // GiB".
  std::string Describe() const;
};

struct AvailableDevice {
  cl::Platform platform;
  cl::Device device;
  DeviceInfo info;
};

// The requested platform or device does not exist; what() lists every platform and device.
class DeviceNotFoundError : public Error {
 public:
  explicit DeviceNotFoundError(const std::string& message) : Error(message) {}
};

DeviceInfo QueryDeviceInfo(const cl::Device& device, std::size_t platformIndex = 0, std::size_t deviceIndex = 0);

// Every device of every platform in enumeration order. No ICD or no platform gives an empty list
// (not an error here: SelectDevice reports it with context).
std::vector<AvailableDevice> ListDevices();

// A multi-line, indented listing of platforms and their devices for error messages and --list.
std::string DescribeDevices(const std::vector<AvailableDevice>& devices);

// Picks the device (see DeviceOptions for how platform and device are matched) and logs the choice
// at info level. Throws DeviceNotFoundError with the full listing when nothing matches.
AvailableDevice SelectDevice(const DeviceOptions& options);

}  // namespace btf::opencl
