// The onion records of an onionBTF (as stored) or of a codeBTF (decoded by the reference texel
// decoder, library/btfcut/mlvq), texel by texel: what btfexport resamples to Bonn sampling.
#pragma once

#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/texel_file.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <memory>
#include <optional>
#include <span>
#include <string>

namespace btf::exporter {

class OnionRecords {
 public:
  // Throws DataError naming `path` unless it is a valid onionBTF or codeBTF (material 0 of a set).
  explicit OnionRecords(const std::string& path);
  format::Kind Kind() const { return kind_; }
  const MaterialInfo& Material() const { return material_; }
  const format::OnionDiscretization& Grid() const { return grid_; }
  std::uint64_t ValuesPerTexel() const { return grid_.ValuesPerChannel() * material_.Channels(); }
  // Texel `texel` (y * width + x), linear, ValuesPerTexel() values.
  void Read(std::uint64_t texel, std::span<float> out);

 private:
  format::Kind kind_;
  MaterialInfo material_;
  format::OnionDiscretization grid_;
  std::optional<format::OnionBtfReader> onion_;
  std::optional<format::CodeBtf> code_;
  std::unique_ptr<mlvq::TexelDecoder> decoder_;  // refers to *code_
};

}  // namespace btf::exporter
