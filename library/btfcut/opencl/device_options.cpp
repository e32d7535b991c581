// Parsing of device-type names and merging of command-line overrides into DeviceOptions.
// No config dependency here, so that tools and tests can use DeviceOptions without the XML layer.
#include "btfcut/opencl/device_options.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace btf::opencl {
namespace {

constexpr std::array<std::pair<std::string_view, DeviceType>, 4> kTypeNames{{
    {"any", DeviceType::kAny},
    {"gpu", DeviceType::kGpu},
    {"cpu", DeviceType::kCpu},
    {"accelerator", DeviceType::kAccelerator},
}};

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return std::ranges::equal(a, b, [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  });
}

}  // namespace

std::optional<DeviceType> ParseDeviceType(std::string_view name) {
  for (const auto& [typeName, type] : kTypeNames) {
    if (EqualsIgnoringCase(name, typeName)) return type;
  }
  return std::nullopt;
}

std::string_view DeviceTypeName(DeviceType type) {
  for (const auto& [typeName, candidate] : kTypeNames) {
    if (candidate == type) return typeName;
  }
  return "unknown";
}

DeviceOptions ApplyDeviceOverrides(DeviceOptions options, const std::optional<std::string>& platform,
                                   const std::optional<std::string>& device) {
  std::string overridden;
  if (platform) {
    options.platform = *platform;
    overridden = "--platform";
  }
  if (device) {
    options.device = *device;
    overridden += overridden.empty() ? "--device" : " and --device";
  }
  if (!overridden.empty()) {
    options.origin = options.origin.empty() ? overridden : overridden + " (over " + options.origin + ")";
  }
  return options;
}

}  // namespace btf::opencl
