// Writing a codeBTF's factor-coded payload: the encoder's half of factor_section.h. The streams
// are deflated once (DeflateFactorStreams) and both the header and the file body come from them.
#pragma once

#include "btfcut/factor/coded_channel.h"
#include "btfcut/formats/factor_section.h"
#include "btfcut/io/byte_codec.h"

#include <cstddef>
#include <vector>

namespace btf::format {

struct FactorStreams {
  std::vector<FactorStreamEntry> entries;    // in file order (factor_section.h)
  std::vector<std::vector<std::byte>> data;  // the zlib streams, same order
};

// Every code vector at the narrowest width that holds it (1, 2 or 4 bytes), deflated at zlib's
// level 9. InternalError when `code` is inconsistent (sizes, component counts, domain).
FactorStreams DeflateFactorStreams(const factor::FactorCode& code);

// The header fields GetFactorHeader reads, for `streams` of `code`.
void PutFactorHeader(io::ByteWriter& out, const factor::FactorCode& code, const FactorStreams& streams);

}  // namespace btf::format
