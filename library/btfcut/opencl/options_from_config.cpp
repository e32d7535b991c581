// <OpenCL> config element -> DeviceOptions. The only file of btf::opencl that touches the config
// API, so that binaries which never read configs do not need its object files.
#include "btfcut/opencl/options_from_config.h"

#include <fmt/format.h>

namespace btf::opencl {

DeviceOptions DeviceOptionsFromConfig(const config::Node& element, DeviceOptions defaults) {
  if (!element) return defaults;
  DeviceOptions options = std::move(defaults);
  // Strings, not ints: "0" selects by index, "nvidia" by name (see DeviceOptions).
  if (auto platform = element.Find<std::string>("platform")) options.platform = *platform;
  if (auto device = element.Find<std::string>("device")) options.device = *device;
  if (auto typeName = element.Find<std::string>("type")) {
    const auto type = ParseDeviceType(*typeName);
    if (!type)
      element.Fail(fmt::format("unknown OpenCL device type '{}' (known: any, gpu, cpu, accelerator)", *typeName));
    options.preferredType = *type;
  }
  if (auto profiling = element.Find<bool>("profiling")) options.profiling = *profiling;
  options.origin = element.Where();
  return options;
}

}  // namespace btf::opencl
