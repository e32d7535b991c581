// (De)serialization of the header parts every format shares: material info, sample encoding and
// direction lists, each validated against our limits with the field named in errors.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/io/byte_codec.h"

#include <vector>

namespace btf::format {

inline constexpr std::uint32_t kMaxResolution = 1u << 16;
inline constexpr std::uint32_t kMaxChannels = 1024;
inline constexpr std::uint32_t kMaxDirections = 1u << 20;

void PutMaterial(io::ByteWriter& out, const MaterialInfo& material);
MaterialInfo GetMaterial(io::ByteReader& in);
void PutEncoding(io::ByteWriter& out, const SampleEncoding& encoding);
SampleEncoding GetEncoding(io::ByteReader& in);
void PutDirections(io::ByteWriter& out, const std::vector<SphericalDirection>& directions);
std::vector<SphericalDirection> GetDirections(io::ByteReader& in, const char* field);
void PutDoubles(io::ByteWriter& out, const std::vector<double>& values);
std::vector<double> GetDoubles(io::ByteReader& in, const char* field, std::uint32_t maxCount);

// Throws DataError (file `path`) naming the first invalid field.
void ValidateMaterial(const std::string& path, const MaterialInfo& material);
void ValidateEncoding(const std::string& path, const SampleEncoding& encoding);
void ValidateDirections(const std::string& path, const char* field, const std::vector<SphericalDirection>& directions);

// Records per block so that a block holds about 4 MiB (at least one record).
std::uint32_t DefaultTexelsPerBlock(std::uint64_t texelBytes, std::uint64_t texelCount);

}  // namespace btf::format
