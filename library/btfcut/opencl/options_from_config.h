// Reads DeviceOptions from a tool's <OpenCL platform="..." device="..." type="..."
// profiling="..."/>. Separate from device_options.h so that only tools that parse configs link the
// config layer.
#pragma once

#include "btfcut/config/config.h"
#include "btfcut/opencl/device_options.h"

namespace btf::opencl {

// `element` may be invalid (no <OpenCL> in the config): `defaults` are returned unchanged.
// Every attribute is optional; an unknown type name is a ConfigError at the element.
DeviceOptions DeviceOptionsFromConfig(const config::Node& element, DeviceOptions defaults = {});

}  // namespace btf::opencl
