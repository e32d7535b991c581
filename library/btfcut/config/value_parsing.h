// Internal: strict, locale-independent conversion of config text to typed values.
// Each parser returns an error phrase ("expected a number, got 'abc'") that callers locate.
#pragma once

#include "btfcut/config/config.h"

#include <string>
#include <string_view>

namespace btf::config {

// Stores the value of `text` in `out` and returns an empty string, or returns what was wrong.
// Defined for bool, int, std::int64_t, unsigned, std::uint64_t, float, double, std::string,
// ByteSize.
template <typename T>
std::string ParseValue(std::string_view text, T& out);

// The value as it would appear in a config, for range messages.
template <typename T>
std::string FormatValue(const T& value);

}  // namespace btf::config
