// The materials of one Compressor run (thesis 3.6): their onionBTF readers, checked up front to
// share what one pipeline and one set of codebooks need (discretization, channels, dynamic range).
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "compress/compressor_config.h"
#include "compress/texel_groups.h"

#include <memory>
#include <string>
#include <vector>

namespace btf::compress {

struct MaterialInput {
  std::string path;
  std::string name;  // in the codeBTF: the config's name, else the onionBTF's material name
  std::unique_ptr<format::OnionBtfReader> reader;
  // The decoded texels for the passes after the search, when they fit the memory budget (Finish).
  std::unique_ptr<HeldTexels> held;
  const format::OnionBtfHeader& Header() const { return reader->Header(); }
};

// Opens config.materials in order. Throws DataError naming the later file, the field that differs
// and the first file when a material does not fit material 0, or when two end up with one name.
std::vector<MaterialInput> OpenMaterials(const CompressorConfig& config);

// The MaterialInfo each material gets in the codeBTF (its header's, renamed).
std::vector<MaterialInfo> MaterialInfos(const std::vector<MaterialInput>& inputs);

}  // namespace btf::compress
