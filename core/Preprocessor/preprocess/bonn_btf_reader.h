// The Preprocessor's reader of Bonn BTF files (DFMF, FMF, PVF and BDI): decodes texels of a crop window to
// linear samples in the tempBTF order (view, light, channel), undoing the colour model, the
// dynamic-range reduction and the cosine factor. Texel-major, so no Reshaper is needed.
#pragma once

#include "preprocess/raw_btf_reader.h"

#include "btfcut/formats/bonn_bdi.h"
#include "btfcut/formats/bonn_dfmf.h"
#include "btfcut/formats/bonn_pvf.h"

#include <memory>
#include <mutex>
#include <optional>

namespace btf::preprocess {

struct BonnReaderOptions {
  std::string file;
  std::string materialName;                       // empty: the file's stem
  std::optional<format::bonn::TexelWindow> crop;  // empty: every texel
  // The log models' epsilon, which the files do not store (btflib's default 1e-5).
  double logEpsilon = format::bonn::kDefaultLogEpsilon;
  // The samples hold log(x + epsilon) (btflib's "dynamic range reduction", known from the
  // measurement, not from the file).
  bool logDynamicRange = false;
  OutputType outputType = OutputType::kAuto;  // auto: f16; u8 is refused (HDR data)
};

class BonnBtfReader {
 public:
  explicit BonnBtfReader(BonnReaderOptions options);
  ~BonnBtfReader();

  format::bonn::Variant Variant() const { return variant_; }
  const format::bonn::CommonHeader& FileHeader() const { return header_; }
  const format::bonn::TexelWindow& Window() const { return window_; }
  // Material of the window, encoding, and the directions with azimuths wrapped into [0, 2 pi).
  const MaterialInfo& Material() const { return material_; }
  const SampleEncoding& Encoding() const { return encoding_; }
  const std::vector<SphericalDirection>& Views() const { return views_; }
  const std::vector<SphericalDirection>& Lights() const { return lights_; }
  std::uint64_t SamplesPerTexel() const { return header_.Directions() * header_.Channels(); }
  // What the reader keeps in memory (the DFMF, FMF or PVF factors), for the budget.
  std::uint64_t HeldBytes() const;

  // Texels [first, first + count) of the window (row-major in it) as linear floats,
  // count * SamplesPerTexel(). Throws DataError naming the texel for a value that is not finite.
  // DFMF, FMF and PVF: safe from several threads; BDI reads the file and serialises.
  void Decode(std::uint64_t first, std::uint64_t count, std::span<float> out) const;

 private:
  void DecodeDfmf(std::uint64_t first, std::uint64_t count, std::span<float> out) const;
  void DecodeFmf(std::uint64_t first, std::uint64_t count, std::span<float> out) const;
  void DecodePvf(std::uint64_t first, std::uint64_t count, std::span<float> out) const;
  void DecodeBdi(std::uint64_t first, std::uint64_t count, std::span<float> out) const;
  void Finish(std::uint64_t first, std::uint64_t count, std::span<float> out) const;

  BonnReaderOptions options_;
  format::bonn::Variant variant_ = format::bonn::Variant::kDfmf;
  format::bonn::CommonHeader header_;
  format::bonn::TexelWindow window_;
  format::bonn::ColorDecoding color_;
  std::vector<float> inverseCosine_;            // per light; empty when the cosine flag is off
  std::optional<format::bonn::DfmfFile> dfmf_;  // DFMF or FMF
  std::optional<format::bonn::PvfFile> pvf_;
  std::optional<format::bonn::BdiLayout> bdi_;
  std::unique_ptr<io::FileCursor> bdiFile_;
  mutable std::mutex bdiMutex_;
  MaterialInfo material_;
  SampleEncoding encoding_;
  std::vector<SphericalDirection> views_;
  std::vector<SphericalDirection> lights_;
};

}  // namespace btf::preprocess
