// Parses config values: integers and floats with std::from_chars (C locale), strict booleans and
// byte sizes with SI and binary suffixes, computed exactly in integers so "1.5GiB" is never
// rounded.
#include "btfcut/config/value_parsing.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace btf::config {
namespace {

std::string_view TrimSpace(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpace) - first + 1);
}

std::string Got(std::string_view expected, std::string_view text) {
  return fmt::format("expected {}, got '{}'", expected, text);
}

// from_chars rejects a leading '+', which people do write ("+5", "+1e3"); a sign alone is still
// bad.
std::string_view SkipPlus(std::string_view text) {
  return text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+' ? text.substr(1) : text;
}

template <typename T>
std::string ParseInteger(std::string_view original, T& out) {
  const std::string_view text = SkipPlus(TrimSpace(original));
  const std::string_view kind = std::is_signed_v<T> ? "an integer" : "a non-negative integer";
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    return Got(fmt::format("an integer from {} to {}", std::numeric_limits<T>::min(), std::numeric_limits<T>::max()),
               original);
  }
  if (ec != std::errc() || end != text.data() + text.size()) return Got(kind, original);
  out = value;
  return {};
}

template <typename T>
std::string ParseFloat(std::string_view original, T& out) {
  const std::string_view text = SkipPlus(TrimSpace(original));
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    return Got(fmt::format("a number within the range of {}", std::is_same_v<T, float> ? "float" : "double"), original);
  }
  if (ec != std::errc() || end != text.data() + text.size()) return Got("a number", original);
  if (!std::isfinite(value)) return Got("a finite number", original);
  out = value;
  return {};
}

constexpr std::string_view kByteSizeExample = "a byte size such as 1000000, 64KiB, 512MiB or 1.5GB";

struct ByteUnit {
  std::string_view suffix;
  std::uint64_t factor;
};
constexpr ByteUnit kByteUnits[] = {
    {"", 1},
    {"B", 1},
    {"kB", 1000},
    {"KB", 1000},
    {"MB", 1000'000},
    {"GB", 1000'000'000},
    {"TB", 1000'000'000'000},
    {"KiB", std::uint64_t{1} << 10},
    {"MiB", std::uint64_t{1} << 20},
    {"GiB", std::uint64_t{1} << 30},
    {"TiB", std::uint64_t{1} << 40},
};

std::string ParseByteSize(std::string_view original, ByteSize& out) {
  __extension__ typedef unsigned __int128 Wide;  // 2^64 * 2^40 and 10^18 * 2^40 both fit
  const std::string_view text = TrimSpace(original);
  std::size_t at = 0;
  std::string_view whole;
  std::string_view fraction;
  while (at < text.size() && text[at] >= '0' && text[at] <= '9') ++at;
  whole = text.substr(0, at);
  if (at < text.size() && text[at] == '.') {
    const std::size_t start = ++at;
    while (at < text.size() && text[at] >= '0' && text[at] <= '9') ++at;
    fraction = text.substr(start, at - start);
  }
  if (whole.empty() && fraction.empty()) return Got(kByteSizeExample, original);
  const std::string_view suffix = TrimSpace(text.substr(at));
  const ByteUnit* unit = nullptr;
  for (const ByteUnit& candidate : kByteUnits) {
    if (candidate.suffix == suffix) unit = &candidate;
  }
  if (unit == nullptr) {
    return Got(fmt::format("{} (units B, KB, MB, GB, TB, KiB, MiB, GiB, TiB)", kByteSizeExample), original);
  }
  while (!fraction.empty() && fraction.back() == '0') fraction.remove_suffix(1);

  const std::string tooLarge = Got("a byte size of at most 18446744073709551615 bytes", original);
  std::uint64_t wholeValue = 0;
  if (!whole.empty()) {
    const auto parsed = std::from_chars(whole.data(), whole.data() + whole.size(), wholeValue);
    if (parsed.ec != std::errc()) return tooLarge;
  }
  Wide bytes = Wide{wholeValue} * unit->factor;
  if (!fraction.empty()) {
    if (fraction.size() > 18) return Got("a byte size with at most 18 decimals", original);
    std::uint64_t fractionValue = 0;
    std::from_chars(fraction.data(), fraction.data() + fraction.size(), fractionValue);
    Wide scale = 1;
    for (std::size_t i = 0; i < fraction.size(); ++i) scale *= 10;
    const Wide fractionBytes = Wide{fractionValue} * unit->factor;
    if (fractionBytes % scale != 0) {
      return fmt::format("'{}' is not a whole number of bytes", original);
    }
    bytes += fractionBytes / scale;
  }
  if (bytes > std::numeric_limits<std::uint64_t>::max()) return tooLarge;
  out.bytes = static_cast<std::uint64_t>(bytes);
  return {};
}

}  // namespace

template <typename T>
std::string ParseValue(std::string_view text, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    const std::string_view word = TrimSpace(text);
    if (word == "true" || word == "1") {
      out = true;
    } else if (word == "false" || word == "0") {
      out = false;
    } else {
      return Got("true, false, 1 or 0", text);
    }
    return {};
  } else if constexpr (std::is_integral_v<T>) {
    return ParseInteger(text, out);
  } else if constexpr (std::is_floating_point_v<T>) {
    return ParseFloat(text, out);
  } else if constexpr (std::is_same_v<T, std::string>) {
    out = std::string(text);
    return {};
  } else {
    static_assert(std::is_same_v<T, ByteSize>, "unsupported config value type");
    return ParseByteSize(text, out);
  }
}

template <typename T>
std::string FormatValue(const T& value) {
  if constexpr (std::is_same_v<T, ByteSize>) {
    return fmt::format("{}", value.bytes);
  } else {
    return fmt::format("{}", value);
  }
}

template std::string ParseValue(std::string_view, bool&);
template std::string ParseValue(std::string_view, int&);
template std::string ParseValue(std::string_view, std::int64_t&);
template std::string ParseValue(std::string_view, unsigned&);
template std::string ParseValue(std::string_view, std::uint64_t&);
template std::string ParseValue(std::string_view, float&);
template std::string ParseValue(std::string_view, double&);
template std::string ParseValue(std::string_view, std::string&);
template std::string ParseValue(std::string_view, ByteSize&);

template std::string FormatValue(const int&);
template std::string FormatValue(const std::int64_t&);
template std::string FormatValue(const unsigned&);
template std::string FormatValue(const std::uint64_t&);
template std::string FormatValue(const float&);
template std::string FormatValue(const double&);
template std::string FormatValue(const ByteSize&);

}  // namespace btf::config
