// Internal: config lists ("0.8 0.5 0.3", "0,5,17") split into items, each parsed like a single
// value, so every list of every tool has the same separators and the same locale independence.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace btf::config {

// Stores the items of `text` in `out` and returns an empty string, or returns what was wrong
// ("item 2 of '1 x 3': expected a number, got 'x'"). Items are separated by a comma, by white
// space, or by a comma with white space around it; a blank text is an empty list, an empty item
// (",,", a leading or trailing comma) is an error. Defined for int, unsigned, std::uint64_t,
// float, double and std::string (names: an item is a word without commas).
template <typename T>
std::string ParseList(std::string_view text, std::vector<T>& out);

}  // namespace btf::config
