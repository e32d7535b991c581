// Writing the checked preamble and header (the reading half: checked_header.cpp).
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/material_codec.h"

#include "btfcut/errors.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/checksum.h"

#include <cstring>

namespace btf::format {

void WriteCheckedHeader(io::AtomicFile& file, const char* magic, std::uint32_t version,
                        std::span<const std::byte> header) {
  if (header.size() > kMaxHeaderBytes) throw InternalError("file header exceeds 64 MiB");
  std::byte preamble[kPreambleBytes] = {};
  std::memcpy(preamble, magic, 8);
  const std::uint32_t words[4] = {version, static_cast<std::uint32_t>(header.size()), io::Crc32(header), 0};
  std::memcpy(preamble + 8, words, sizeof(words));
  file.Write(std::span<const std::byte>(preamble, kPreambleBytes));
  file.Write(header);
}

void PutDiscretization(io::ByteWriter& out, const OnionDiscretization& discretization) {
  PutDoubles(out, discretization.viewAzimuths);
  PutDoubles(out, discretization.viewElevations);
  PutDoubles(out, discretization.alphas);
  PutDoubles(out, discretization.betas);
}

void PutMaterialAndDiscretization(io::ByteWriter& out, const MaterialInfo& material,
                                  const OnionDiscretization& discretization) {
  PutMaterial(out, material);
  PutDiscretization(out, discretization);
}

}  // namespace btf::format
