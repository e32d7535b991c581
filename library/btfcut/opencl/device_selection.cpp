// Platform/device enumeration, matching by index or name substring, and the chosen-device log line.
// A wrong request fails with the list of what exists, so users can fix --device without clinfo.
#include "btfcut/opencl/device_selection.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <mutex>
#include <optional>

#include "btfcut/log.h"
#include "btfcut/opencl/cl_error.h"

namespace btf::opencl {
namespace {

// "0" -> 0; anything that is not only digits -> nullopt (then it is a name substring).
std::optional<std::size_t> ParseIndex(const std::string& text) {
  if (text.empty() || !std::ranges::all_of(text, [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool ContainsIgnoringCase(const std::string& haystack, const std::string& needle) {
  return Lower(haystack).find(Lower(needle)) != std::string::npos;
}

// Drivers pad some strings with trailing NULs or blanks.
std::string Trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\0' || std::isspace(static_cast<unsigned char>(text.back())))) {
    text.pop_back();
  }
  return text;
}

DeviceType TypeOf(cl_device_type type) {
  if (type & CL_DEVICE_TYPE_GPU) return DeviceType::kGpu;
  if (type & CL_DEVICE_TYPE_ACCELERATOR) return DeviceType::kAccelerator;
  if (type & CL_DEVICE_TYPE_CPU) return DeviceType::kCpu;
  return DeviceType::kAny;
}

std::string TypeLabel(DeviceType type) {
  switch (type) {
    case DeviceType::kGpu:
      return "GPU";
    case DeviceType::kCpu:
      return "CPU";
    case DeviceType::kAccelerator:
      return "accelerator";
    case DeviceType::kAny:
      break;
  }
  return "other";
}

std::string Requested(const DeviceOptions& options) {
  std::string text = fmt::format("platform='{}' device='{}'", options.platform, options.device);
  if (!options.origin.empty()) text += " (from " + options.origin + ")";
  return text;
}

[[noreturn]] void ThrowNotFound(const std::string& what, const DeviceOptions& options,
                                const std::vector<AvailableDevice>& devices) {
  throw DeviceNotFoundError(fmt::format("{} for OpenCL {}; {}", what, Requested(options), DescribeDevices(devices)));
}

}  // namespace

std::string DeviceInfo::Describe() const {
  return fmt::format("platform {} '{}', device {} '{}' ({}), driver {}, {}, {} compute units, {:.1f} GiB",
                     platformIndex, platformName, deviceIndex, deviceName, TypeLabel(type), driverVersion,
                     openclCVersion, computeUnits, static_cast<double>(globalMemoryBytes) / (1024.0 * 1024.0 * 1024.0));
}

DeviceInfo QueryDeviceInfo(const cl::Device& device, std::size_t platformIndex, std::size_t deviceIndex) {
  try {
    DeviceInfo info;
    info.platformIndex = platformIndex;
    info.deviceIndex = deviceIndex;
    const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
    info.platformName = Trimmed(platform.getInfo<CL_PLATFORM_NAME>());
    info.platformVersion = Trimmed(platform.getInfo<CL_PLATFORM_VERSION>());
    info.deviceName = Trimmed(device.getInfo<CL_DEVICE_NAME>());
    info.deviceVendor = Trimmed(device.getInfo<CL_DEVICE_VENDOR>());
    info.driverVersion = Trimmed(device.getInfo<CL_DRIVER_VERSION>());
    info.deviceVersion = Trimmed(device.getInfo<CL_DEVICE_VERSION>());
    info.openclCVersion = Trimmed(device.getInfo<CL_DEVICE_OPENCL_C_VERSION>());
    info.type = TypeOf(device.getInfo<CL_DEVICE_TYPE>());
    info.computeUnits = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
    info.globalMemoryBytes = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
    info.maxWorkGroupSize = device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
    info.doubles = device.getInfo<CL_DEVICE_DOUBLE_FP_CONFIG>() != 0;
    return info;
  } catch (const cl::Error& error) {
    ThrowOpenCLError(error, "querying device information");
  }
}

std::vector<AvailableDevice> ListDevices() {
  // The ICD loader and the driver initialise on a process's first platform query, and that first
  // query is not safe from several threads at once here (ocl-icd + PoCL 3.1: a renderer loading
  // materials in parallel saw "no platform" on some threads). One discovery at a time.
  static std::mutex discovery;
  const std::lock_guard lock(discovery);
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    // The ICD loader reports "no platform" as CL_PLATFORM_NOT_FOUND_KHR; that is an empty list.
    return {};
  }
  std::vector<AvailableDevice> devices;
  for (std::size_t p = 0; p < platforms.size(); ++p) {
    std::vector<cl::Device> platformDevices;
    try {
      platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &platformDevices);
    } catch (const cl::Error&) {
      continue;  // CL_DEVICE_NOT_FOUND: a platform without devices
    }
    for (std::size_t d = 0; d < platformDevices.size(); ++d) {
      devices.push_back({platforms[p], platformDevices[d], QueryDeviceInfo(platformDevices[d], p, d)});
    }
  }
  return devices;
}

std::string DescribeDevices(const std::vector<AvailableDevice>& devices) {
  if (devices.empty()) {
    return "no OpenCL platform with a device is available (is an OpenCL driver / ICD installed?)";
  }
  std::string text = "available OpenCL platforms and devices:";
  std::optional<std::size_t> lastPlatform;
  for (const AvailableDevice& entry : devices) {
    const DeviceInfo& info = entry.info;
    if (info.platformIndex != lastPlatform) {
      text += fmt::format("\n  platform {} '{}' ({})", info.platformIndex, info.platformName, info.platformVersion);
      lastPlatform = info.platformIndex;
    }
    text += fmt::format("\n    device {} '{}' ({}, {}, driver {}, {} compute units)", info.deviceIndex, info.deviceName,
                        TypeLabel(info.type), info.openclCVersion, info.driverVersion, info.computeUnits);
  }
  return text;
}

AvailableDevice SelectDevice(const DeviceOptions& options) {
  const std::vector<AvailableDevice> devices = ListDevices();
  if (devices.empty()) ThrowNotFound("no device", options, devices);

  // The platform request narrows the candidates to one platform: the first that matches.
  std::vector<const AvailableDevice*> candidates;
  if (options.platform.empty()) {
    for (const AvailableDevice& entry : devices) candidates.push_back(&entry);
  } else {
    const std::optional<std::size_t> index = ParseIndex(options.platform);
    std::optional<std::size_t> platform;
    for (const AvailableDevice& entry : devices) {
      const bool match =
          index ? entry.info.platformIndex == *index : ContainsIgnoringCase(entry.info.platformName, options.platform);
      if (match && (!platform || *platform == entry.info.platformIndex)) {
        platform = entry.info.platformIndex;
        candidates.push_back(&entry);
      }
    }
    if (candidates.empty()) ThrowNotFound("no platform matches", options, devices);
  }

  const AvailableDevice* chosen = nullptr;
  if (options.device.empty()) {
    for (const AvailableDevice* entry : candidates) {
      if (options.preferredType == DeviceType::kAny || entry->info.type == options.preferredType) {
        chosen = entry;
        break;
      }
    }
    if (chosen == nullptr) {
      // The preferred type is a preference: fall back to whatever exists (PoCL's CPU here).
      chosen = candidates.front();
      log::Debug("no OpenCL {} device found; using the first device", DeviceTypeName(options.preferredType));
    }
  } else if (const std::optional<std::size_t> index = ParseIndex(options.device)) {
    if (*index < candidates.size()) chosen = candidates[*index];
  } else {
    for (const AvailableDevice* entry : candidates) {
      if (ContainsIgnoringCase(entry->info.deviceName, options.device)) {
        chosen = entry;
        break;
      }
    }
  }
  if (chosen == nullptr) ThrowNotFound("no device matches", options, devices);

  log::Info("OpenCL: {}", chosen->info.Describe());
  return *chosen;
}

}  // namespace btf::opencl
