// Splits config lists at commas and white space and parses every item with ParseValue, the
// parser of single values (std::from_chars: the process locale never changes a number).
#include "btfcut/config/list_parsing.h"

#include "btfcut/config/config.h"

#include <fmt/format.h>

#include <cstdint>
#include <utility>

namespace btf::config {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The items, or an error phrase when one is empty. Whether a list may be empty is for the caller.
std::string SplitItems(std::string_view text, std::vector<std::string_view>& items) {
  std::size_t at = 0;
  const auto skipSpace = [&] {
    while (at < text.size() && IsSpace(text[at])) ++at;
  };
  const auto emptyItem = [&] { return fmt::format("item {} of '{}' is empty", items.size() + 1, text); };
  skipSpace();
  while (at < text.size()) {
    const std::size_t start = at;
    while (at < text.size() && !IsSpace(text[at]) && text[at] != ',') ++at;
    if (at == start) return emptyItem();
    items.push_back(text.substr(start, at - start));
    skipSpace();
    if (at < text.size() && text[at] == ',') {
      ++at;
      skipSpace();
      if (at == text.size()) return emptyItem();
    }
  }
  return {};
}

}  // namespace

template <typename T>
std::string ParseList(std::string_view text, std::vector<T>& out) {
  std::vector<std::string_view> items;
  if (std::string error = SplitItems(text, items); !error.empty()) return error;
  std::vector<T> values(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string error = ParseValue(items[i], values[i]);
    if (!error.empty()) return fmt::format("item {} of '{}': {}", i + 1, text, error);
  }
  out = std::move(values);
  return {};
}

template std::string ParseList(std::string_view, std::vector<int>&);
template std::string ParseList(std::string_view, std::vector<unsigned>&);
template std::string ParseList(std::string_view, std::vector<std::uint64_t>&);
template std::string ParseList(std::string_view, std::vector<float>&);
template std::string ParseList(std::string_view, std::vector<double>&);
template std::string ParseList(std::string_view, std::vector<std::string>&);

}  // namespace btf::config
