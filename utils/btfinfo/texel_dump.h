// One texel's full angular data as CSV: a row per sample, directions in degrees, then one column
// per channel of linear values (btfinfo --texel X Y --out F.csv).
#pragma once

#include <cstdint>
#include <string>

namespace btf::info {

// Columns: view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg
// (onionBTF and codeBTF add alpha_deg,beta_deg), then one column per channel named after the
// channel. material: which material of a codeBTF set (0 for every other file).
std::string TexelCsv(const std::string& path, std::uint32_t x, std::uint32_t y, std::uint32_t material = 0);

}  // namespace btf::info
