// Typed attribute and text access of Node (Get, Find, GetInRange, TextAs, GetList, TextAsList)
// over value_parsing and list_parsing. Explicitly instantiated for the supported types so the
// parsers stay out of the header.
#include "btfcut/config/config.h"
#include "btfcut/config/list_parsing.h"
#include "btfcut/config/value_parsing.h"

#include <fmt/format.h>

namespace btf::config {

template <typename T>
T Node::Get(std::string_view attribute) const {
  const std::string raw = RawAttribute(attribute);
  T value{};
  const std::string error = ParseValue(raw, value);
  if (!error.empty()) FailAttribute(attribute, error);
  return value;
}

template <typename T>
T Node::Get(std::string_view attribute, T fallback) const {
  std::optional<T> value = Find<T>(attribute);
  return value ? std::move(*value) : std::move(fallback);
}

template <typename T>
std::optional<T> Node::Find(std::string_view attribute) const {
  if (!Has(attribute)) return std::nullopt;
  return Get<T>(attribute);
}

template <typename T>
T Node::GetInRange(std::string_view attribute, T lo, T hi) const {
  const T value = Get<T>(attribute);
  if (value < lo || hi < value) {
    FailAttribute(attribute, fmt::format("expected a value in [{}, {}], got '{}'", FormatValue(lo), FormatValue(hi),
                                         RawAttribute(attribute)));
  }
  return value;
}

template <typename T>
T Node::GetInRange(std::string_view attribute, T lo, T hi, T fallback) const {
  return Has(attribute) ? GetInRange(attribute, lo, hi) : fallback;
}

template <typename T>
T Node::TextAs() const {
  const std::string text = Text();
  T value{};
  const std::string error = ParseValue(text, value);
  if (!error.empty()) Fail(fmt::format("text of <{}>: {}", Name(), error));
  return value;
}

template <typename T>
std::vector<T> Node::GetList(std::string_view attribute) const {
  std::vector<T> values;
  const std::string error = ParseList(RawAttribute(attribute), values);
  if (!error.empty()) FailAttribute(attribute, error);
  return values;
}

template <typename T>
std::vector<T> Node::TextAsList() const {
  std::vector<T> values;
  const std::string error = ParseList(Text(), values);
  if (!error.empty()) Fail(fmt::format("text of <{}>: {}", Name(), error));
  return values;
}

#define BTF_CONFIG_INSTANTIATE_GET(T)                              \
  template T Node::Get<T>(std::string_view) const;                 \
  template T Node::Get<T>(std::string_view, T) const;              \
  template std::optional<T> Node::Find<T>(std::string_view) const; \
  template T Node::TextAs<T>() const;
#define BTF_CONFIG_INSTANTIATE_RANGE(T)                         \
  template T Node::GetInRange<T>(std::string_view, T, T) const; \
  template T Node::GetInRange<T>(std::string_view, T, T, T) const;

BTF_CONFIG_INSTANTIATE_GET(bool)
BTF_CONFIG_INSTANTIATE_GET(int)
BTF_CONFIG_INSTANTIATE_GET(std::int64_t)
BTF_CONFIG_INSTANTIATE_GET(unsigned)
BTF_CONFIG_INSTANTIATE_GET(std::uint64_t)
BTF_CONFIG_INSTANTIATE_GET(float)
BTF_CONFIG_INSTANTIATE_GET(double)
BTF_CONFIG_INSTANTIATE_GET(std::string)
BTF_CONFIG_INSTANTIATE_GET(ByteSize)
BTF_CONFIG_INSTANTIATE_RANGE(int)
BTF_CONFIG_INSTANTIATE_RANGE(std::int64_t)
BTF_CONFIG_INSTANTIATE_RANGE(unsigned)
BTF_CONFIG_INSTANTIATE_RANGE(std::uint64_t)
BTF_CONFIG_INSTANTIATE_RANGE(float)
BTF_CONFIG_INSTANTIATE_RANGE(double)
BTF_CONFIG_INSTANTIATE_RANGE(ByteSize)

#define BTF_CONFIG_INSTANTIATE_LIST(T)                              \
  template std::vector<T> Node::GetList<T>(std::string_view) const; \
  template std::vector<T> Node::TextAsList<T>() const;

BTF_CONFIG_INSTANTIATE_LIST(int)
BTF_CONFIG_INSTANTIATE_LIST(unsigned)
BTF_CONFIG_INSTANTIATE_LIST(std::uint64_t)
BTF_CONFIG_INSTANTIATE_LIST(float)
BTF_CONFIG_INSTANTIATE_LIST(double)
BTF_CONFIG_INSTANTIATE_LIST(std::string)

#undef BTF_CONFIG_INSTANTIATE_GET
#undef BTF_CONFIG_INSTANTIATE_LIST
#undef BTF_CONFIG_INSTANTIATE_RANGE

}  // namespace btf::config
