// Internal: the formatting half of config values; ParseValue (config.h) is the parsing half,
// public because callers that take a value apart themselves need it too.
#pragma once

#include "btfcut/config/config.h"

#include <string>
#include <string_view>

namespace btf::config {

// The value as it would appear in a config, for range messages.
template <typename T>
std::string FormatValue(const T& value);

}  // namespace btf::config
