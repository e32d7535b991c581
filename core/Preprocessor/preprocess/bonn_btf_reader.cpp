// BonnBtfReader: DFMF, FMF and PVF texels as products of the two factor matrices (Eigen; PVF per
// view, plus its mean), BDI texels as the stored half floats; then colour model, dynamic range and cosine, and the
// finiteness check.
#include "preprocess/bonn_btf_reader.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

#include <Imath/half.h>
#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace btf::preprocess {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
namespace bonn = format::bonn;

// Below this cosine (light within 0.06 degrees of grazing) dividing it out would turn rounding
// noise into huge values; such a file is refused rather than decoded into garbage.
constexpr double kMinCosine = 1e-3;

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

BonnBtfReader::BonnBtfReader(BonnReaderOptions options) : options_(std::move(options)) {
  const std::string& path = options_.file;
  {
    io::FileCursor probe(path);
    variant_ = bonn::ReadSignature(probe).variant;
  }
  switch (variant_) {
    case bonn::Variant::kDfmf:
      dfmf_ = bonn::ReadDfmf(path, options_.crop);
      header_ = dfmf_->header;
      window_ = dfmf_->window;
      color_.model = static_cast<bonn::ColorModel>(dfmf_->colorModel);
      color_.mean = dfmf_->colorMean;
      color_.matrix = dfmf_->colorMatrix;
      break;
    case bonn::Variant::kBdi:
      bdiFile_ = std::make_unique<io::FileCursor>(path);
      bdi_ = bonn::ReadBdiLayout(*bdiFile_);
      header_ = bdi_->header;
      window_ = options_.crop.value_or(bonn::TexelWindow{0, 0, header_.width, header_.height});
      bonn::CheckWindow(path, header_, window_);
      break;
    case bonn::Variant::kFmf:
      dfmf_ = bonn::ReadFmf(path, options_.crop);
      header_ = dfmf_->header;
      window_ = dfmf_->window;
      if (dfmf_->logDynamicRange) options_.logDynamicRange = true;
      break;
    case bonn::Variant::kPvf:
      pvf_ = bonn::ReadPvf(path, options_.crop);
      header_ = pvf_->header;
      window_ = pvf_->window;
      break;
  }
  color_.epsilon = options_.logEpsilon;
  color_.logDynamicRange = options_.logDynamicRange;

  if (header_.meta.cosineFlag) {
    for (std::size_t l = 0; l < header_.lights.size(); ++l) {
      const double c = std::cos(header_.lights[l].elevation);
      if (c < kMinCosine) {
        throw DataError(path, "cosine flag",
                        fmt::format("is set, but light {} lies at {:.3f} degrees, where its cosine ({}) cannot be "
                                    "divided out",
                                    l, header_.lights[l].elevation * 180 / std::numbers::pi, c));
      }
      inverseCosine_.push_back(static_cast<float>(1.0 / c));
    }
  }
  for (const auto& d : header_.views) views_.push_back({d.elevation, geometry::WrapAzimuth(d.azimuth)});
  for (const auto& d : header_.lights) lights_.push_back({d.elevation, geometry::WrapAzimuth(d.azimuth)});

  material_ = bonn::MaterialOf(header_, options_.materialName.empty() ? Stem(path) : options_.materialName,
                               fmt::format("bonn-{} {}", ToString(variant_), path));
  material_.width = window_.width;
  material_.height = window_.height;
  if (options_.outputType == OutputType::kU8) {
    throw DataError(path, "sampleType", "Bonn files hold HDR floats; store them as f16 or f32, not u8");
  }
  encoding_ = SampleEncoding{};
  encoding_.type = options_.outputType == OutputType::kF32 ? SampleType::kF32 : SampleType::kF16;
  log::Info("{}: {} file, {} views x {} lights, {} x {} texels ({} channels){}; window x {} y {} {} x {}{}", path,
            ToString(variant_), views_.size(), lights_.size(), header_.width, header_.height, header_.Channels(),
            dfmf_ && !dfmf_->channelsInRows ? fmt::format(", colour model {}", ToString(color_.model)) : "", window_.x,
            window_.y, window_.width, window_.height, header_.meta.cosineFlag ? ", cosine divided out" : "");
  if (bdi_ && bdi_->storedTexels < std::uint64_t{header_.width} * header_.height) {
    log::Warn("{}: {} of {} texels are absent (sparse BDI); they are written as black", path,
              std::uint64_t{header_.width} * header_.height - bdi_->storedTexels,
              std::uint64_t{header_.width} * header_.height);
  }
}

BonnBtfReader::~BonnBtfReader() = default;

std::uint64_t BonnBtfReader::HeldBytes() const {
  std::uint64_t bytes = 0;
  if (dfmf_)
    for (const auto& c : dfmf_->channels) bytes += (c.directions.size() + c.texels.size()) * sizeof(float);
  if (pvf_)
    for (const auto& v : pvf_->views) bytes += (v.mean.size() + v.basis.size() + v.weights.size()) * sizeof(float);
  if (bdi_) bytes += bdi_->mask.size() + bdi_->storageIndex.size() * sizeof(std::uint64_t);
  return bytes;
}

void BonnBtfReader::Decode(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  BTF_CHECK(first + count <= window_.Texels());
  BTF_CHECK_EQ(out.size(), count * SamplesPerTexel());
  if (dfmf_) {
    DecodeDfmf(first, count, out);
  } else if (pvf_) {
    DecodePvf(first, count, out);
  } else {
    DecodeBdi(first, count, out);
  }
  Finish(first, count, out);
}

void BonnBtfReader::DecodeDfmf(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  const std::uint64_t directions = header_.Directions();
  const std::uint32_t channels = header_.Channels();
  if (dfmf_->channelsInRows) {
    DecodeFmf(first, count, out);
    return;
  }
  for (std::uint32_t c = 0; c < channels; ++c) {
    const bonn::DfmfChannel& ch = dfmf_->channels[c];
    const Eigen::Index k = ch.components;
    const Eigen::Map<const RowMatrix> angular(ch.directions.data(), static_cast<Eigen::Index>(directions), k);
    const Eigen::Map<const RowMatrix> spatial(ch.texels.data() + first * ch.components,
                                              static_cast<Eigen::Index>(count), k);
    const RowMatrix product = spatial * angular.transpose();  // texels x directions
    for (std::uint64_t t = 0; t < count; ++t) {
      const float* row = product.data() + t * directions;
      float* texel = out.data() + t * directions * channels + c;
      for (std::uint64_t d = 0; d < directions; ++d) texel[d * channels] = row[d];
    }
  }
}

// FMF: one product; with (direction, channel) rows it is the tempBTF record itself, with
// (texel, channel) rows its rows are scattered by channel.
void BonnBtfReader::DecodeFmf(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  const bonn::DfmfChannel& f = dfmf_->channels[0];
  const std::uint64_t channels = header_.Channels(), directions = header_.Directions();
  const Eigen::Index k = f.components;
  const std::uint64_t texelRows = f.directionsInU ? 1 : channels;
  const std::uint64_t directionRows = f.directionsInU ? directions * channels : directions;
  const Eigen::Map<const RowMatrix> angular(f.directions.data(), static_cast<Eigen::Index>(directionRows), k);
  const Eigen::Map<const RowMatrix> spatial(f.texels.data() + first * texelRows * f.components,
                                            static_cast<Eigen::Index>(count * texelRows), k);
  if (f.directionsInU) {
    Eigen::Map<RowMatrix>(out.data(), static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(directionRows)) =
        spatial * angular.transpose();
    return;
  }
  const RowMatrix product = spatial * angular.transpose();  // (texel, channel) x directions
  for (std::uint64_t t = 0; t < count; ++t)
    for (std::uint64_t c = 0; c < channels; ++c)
      for (std::uint64_t d = 0; d < directions; ++d)
        out[(t * directions + d) * channels + c] =
            product(static_cast<Eigen::Index>(t * channels + c), static_cast<Eigen::Index>(d));
}

// PVF: per view one product plus the mean. With texels in the weights its rows are the view's
// (light, channel) block of each texel record; else its rows are (texel, channel) pairs and its
// columns the lights.
void BonnBtfReader::DecodePvf(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  const std::uint64_t channels = header_.Channels(), lights = header_.lights.size();
  const std::uint64_t samples = SamplesPerTexel(), block = lights * channels;
  for (std::size_t v = 0; v < pvf_->views.size(); ++v) {
    const bonn::PvfView& view = pvf_->views[v];
    const Eigen::Index k = view.components;
    if (view.texelsInWeights) {
      const Eigen::Map<const RowMatrix> basis(view.basis.data(), static_cast<Eigen::Index>(block), k);
      const Eigen::Map<const RowMatrix> weights(view.weights.data() + first * view.components,
                                                static_cast<Eigen::Index>(count), k);
      const RowMatrix product = weights * basis.transpose();  // texels x (light, channel)
      for (std::uint64_t t = 0; t < count; ++t) {
        const float* row = product.data() + t * block;
        float* texel = out.data() + t * samples + v * block;
        for (std::uint64_t j = 0; j < block; ++j) texel[j] = row[j] + view.mean[j];
      }
      continue;
    }
    const Eigen::Map<const RowMatrix> basis(view.basis.data() + first * channels * view.components,
                                            static_cast<Eigen::Index>(count * channels), k);
    const Eigen::Map<const RowMatrix> weights(view.weights.data(), static_cast<Eigen::Index>(lights), k);
    const RowMatrix product = basis * weights.transpose();  // (texel, channel) x lights
    for (std::uint64_t t = 0; t < count; ++t)
      for (std::uint64_t c = 0; c < channels; ++c) {
        const float mean = view.mean[(first + t) * channels + c];
        const float* row = product.data() + (t * channels + c) * lights;
        float* texel = out.data() + t * samples + v * block + c;
        for (std::uint64_t l = 0; l < lights; ++l) texel[l * channels] = row[l] + mean;
      }
  }
}

void BonnBtfReader::DecodeBdi(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  const std::uint64_t samples = SamplesPerTexel();
  std::vector<std::uint16_t> raw(samples);
  std::lock_guard lock(bdiMutex_);
  for (std::uint64_t t = 0; t < count; ++t) {
    const std::uint64_t x = window_.x + (first + t) % window_.width, y = window_.y + (first + t) / window_.width;
    const std::uint64_t storage = bdi_->storageIndex[y * header_.width + x];
    float* texel = out.data() + t * samples;
    if (storage == bonn::BdiLayout::kAbsent) {
      std::fill(texel, texel + samples, 0.0f);
      continue;
    }
    bdiFile_->SeekTo(bdi_->OffsetOf(storage));
    bdiFile_->ReadBytes(std::as_writable_bytes(std::span(raw)), "chunk");
    for (std::uint64_t s = 0; s < samples; ++s) {
      Imath::half h;
      h.setBits(raw[s]);
      texel[s] = static_cast<float>(h);
    }
  }
}

void BonnBtfReader::Finish(std::uint64_t first, std::uint64_t count, std::span<float> out) const {
  const std::uint64_t samples = SamplesPerTexel();
  const std::uint32_t channels = header_.Channels();
  const std::uint64_t lights = header_.lights.size();
  for (std::uint64_t t = 0; t < count; ++t) {
    const std::span<float> texel = out.subspan(t * samples, samples);
    bonn::Undecorrelate(color_, channels, texel);
    if (!inverseCosine_.empty()) {
      for (std::uint64_t s = 0; s < samples; ++s) texel[s] *= inverseCosine_[(s / channels) % lights];
    }
    for (std::uint64_t s = 0; s < samples; ++s) {
      if (std::isfinite(texel[s])) continue;
      const std::uint64_t x = window_.x + (first + t) % window_.width, y = window_.y + (first + t) / window_.width;
      throw DataError(options_.file, "samples",
                      fmt::format("texel x {} y {}, view {}, light {}, channel {} decodes to {} (check the colour "
                                  "model, the log epsilon and the factors)",
                                  x, y, s / channels / lights, (s / channels) % lights, s % channels, texel[s]));
    }
  }
}

}  // namespace btf::preprocess
