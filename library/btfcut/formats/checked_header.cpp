// The checked preamble and header of codeBTF and pcaBTF files: every field validated before the
// header is allocated or parsed.
#include "btfcut/formats/checked_header.h"

#include "btfcut/errors.h"
#include "btfcut/formats/material_codec.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/io/checksum.h"

#include <cstring>
#include <filesystem>

namespace btf::format {

CheckedFile::CheckedFile(const std::string& path, const char* magic, const char* kind, std::uint32_t minVersion,
                         std::uint32_t maxVersion)
    : path_(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path, "is a folder, expected a file");
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) ThrowErrno(path, "cannot open");
  try {
    fileSize_ = std::filesystem::file_size(path);
    if (fileSize_ < kPreambleBytes) {
      throw DataError(
          path, "preamble",
          fmt::format("file is {} bytes, shorter than the {}-byte preamble of a {}", fileSize_, kPreambleBytes, kind));
    }
    std::byte preamble[kPreambleBytes];
    Read(preamble, "the preamble");
    if (std::memcmp(preamble, magic, 8) != 0) {
      for (Kind other : kAllKinds) {
        if (std::memcmp(preamble, Magic(other), 8) == 0) {
          throw DataError(path, "magic", fmt::format("is a {} file, expected a {}", KindName(other), kind));
        }
      }
      throw DataError(path, "magic", fmt::format("not a {} file (bad magic)", kind));
    }
    std::uint32_t words[4];
    std::memcpy(words, preamble + 8, sizeof(words));
    if (words[0] < minVersion || words[0] > maxVersion) {
      throw DataError(path, "version",
                      minVersion == maxVersion ? fmt::format("{} version {} is not supported (this build reads {})",
                                                             kind, words[0], maxVersion)
                                               : fmt::format("{} version {} is not supported (this build reads {}..{})",
                                                             kind, words[0], minVersion, maxVersion));
    }
    version_ = words[0];
    if (words[1] > kMaxHeaderBytes || words[1] > fileSize_ - kPreambleBytes) {
      throw DataError(path, "header size",
                      fmt::format("header of {} bytes does not fit the {}-byte file", words[1], fileSize_));
    }
    if (words[3] != 0) throw DataError(path, "reserved", "must be 0");
    header_.resize(words[1]);
    Read(header_, "the header");
    if (io::ChecksumMismatch(io::Crc32(header_), words[2]))
      throw DataError(path, "header checksum", "mismatch: the header is corrupt");
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

CheckedFile::~CheckedFile() { std::fclose(file_); }

void CheckedFile::Read(std::span<std::byte> out, const std::string& what) {
  if (std::fread(out.data(), 1, out.size(), file_) != out.size())
    ThrowErrno(path_, fmt::format("cannot read {}", what));
}

void CheckedFile::ReadAt(std::uint64_t offset, std::span<std::byte> out, const std::string& what) {
  if (fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) ThrowErrno(path_, fmt::format("cannot read {}", what));
  Read(out, what);
}

OnionDiscretization GetDiscretization(io::ByteReader& in) {
  OnionDiscretization discretization;
  discretization.viewAzimuths = GetDoubles(in, "view azimuths", kMaxDiscretizationSteps);
  discretization.viewElevations = GetDoubles(in, "view elevations", kMaxDiscretizationSteps);
  discretization.alphas = GetDoubles(in, "alphas", kMaxDiscretizationSteps);
  discretization.betas = GetDoubles(in, "betas", kMaxDiscretizationSteps);
  return discretization;
}

void GetMaterialAndDiscretization(io::ByteReader& in, const std::string& path, MaterialInfo& material,
                                  OnionDiscretization& discretization) {
  material = GetMaterial(in);
  discretization = GetDiscretization(in);
  OnionBtfHeader check;  // the same discretization and material rules as the onionBTF
  check.material = material;
  check.discretization = discretization;
  check.texelsPerBlock = 1;
  ValidateOnionBtfHeader(path, check);
}

}  // namespace btf::format
