// Which OpenCL platform and device a tool runs on, as requested by config and command line.
// Filled from <OpenCL platform="0" device="0" type="gpu"/> (options_from_config.h) and
// --platform/--device.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace btf::opencl {

enum class DeviceType { kAny, kGpu, kCpu, kAccelerator };

// "any", "gpu", "cpu", "accelerator" (case-insensitive); nullopt for anything else.
std::optional<DeviceType> ParseDeviceType(std::string_view name);
std::string_view DeviceTypeName(DeviceType type);

struct DeviceOptions {
  // Empty: any platform. All digits: index into the platform list. Otherwise a case-insensitive
  // substring of the platform name ("pocl", "nvidia").
  std::string platform;
  // Empty: choose by preferredType. All digits: index of the device within the chosen platform, or
  // within all devices of all platforms in enumeration order when `platform` is empty. Otherwise a
  // case-insensitive substring of the device name.
  std::string device;
  // Used only when `device` is empty: the first device of this type wins, else the first device.
  DeviceType preferredType = DeviceType::kGpu;
  bool profiling = false;  // command queue with CL_QUEUE_PROFILING_ENABLE (kernel timings)
  // Where platform/device were requested ("config.xml:12", "--device"), for error messages.
  std::string origin;
};

// Command-line overrides (--platform, --device) win over what the config said; the origin follows.
DeviceOptions ApplyDeviceOverrides(DeviceOptions options, const std::optional<std::string>& platform,
                                   const std::optional<std::string>& device);

}  // namespace btf::opencl
