// The body of the Bonn fuzz targets (fuzz_bonn_dfmf, _fmf, _pvf, _bdi): the input follows the
// target's signature, so that no execution is spent finding one; then the Preprocessor's reader
// parses the header, walks the layout and decodes texels, none of which may be NaN or infinite.
#pragma once

#include "btfcut/errors.h"
#include "fuzz_input.h"
#include "preprocess/bonn_btf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace btf::fuzz {

inline int FuzzBonn(const char* signature, const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> file(signature, signature + std::strlen(signature));
  file.insert(file.end(), data, data + size);
  preprocess::BonnReaderOptions options;
  options.file = WriteInput("in.btf", file.data(), file.size());
  try {
    const preprocess::BonnBtfReader reader(options);
    // Sizes were checked against the file, but a DFMF header may still claim many texels of
    // few bytes each: cap what one execution decodes.
    const std::uint64_t texels = std::min<std::uint64_t>(reader.Window().Texels(), 64);
    std::vector<float> values(texels * reader.SamplesPerTexel());
    reader.Decode(0, texels, values);
    for (float v : values) BTF_FUZZ_ASSERT(std::isfinite(v));
  } catch (const btf::Error&) {
  }
  return 0;
}

}  // namespace btf::fuzz
