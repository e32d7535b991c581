// onionBTF: the Resampler's output — every texel resampled to the Onion-Slices parameterization,
// records of values[viewAzimuth][viewElevation][alpha][beta][channel] (beta fastest, Fig. 3.3).
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/texel_file.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::format {

// The most steps a discretization's angle may have (each reader checks before allocating).
inline constexpr std::uint32_t kMaxDiscretizationSteps = 4096;

inline constexpr std::uint32_t kOnionBtfVersion = 1;

// The sampled coordinates of each of the four angular dimensions, in radians, stored explicitly
// so that a file describes itself (the Resampler documents how it chooses them).
struct OnionDiscretization {
  std::vector<double> viewAzimuths;    // θV in the thesis, n = 16 by default
  std::vector<double> viewElevations;  // φV, n = 7
  std::vector<double> alphas;          // α, n = 11
  std::vector<double> betas;           // β, n = 11
  std::uint64_t ValuesPerChannel() const {
    return std::uint64_t{viewAzimuths.size()} * viewElevations.size() * alphas.size() * betas.size();
  }
  bool operator==(const OnionDiscretization&) const = default;
};

struct OnionBtfHeader {
  MaterialInfo material;
  SampleEncoding encoding;  // kF32 or kF16, linear
  OnionDiscretization discretization;
  std::string resampler;  // provenance: interpolator and its parameters
  // The measured views and lights of the source tempBTF: the raw size of the compression ratio
  // (views x lights x texels x channels, the thesis' convention) needs them. 0 = unknown.
  std::uint32_t sourceViews = 0;
  std::uint32_t sourceLights = 0;
  std::uint32_t texelsPerBlock = 0;  // 0: the writer picks blocks of about 4 MiB

  std::uint64_t ValuesPerTexel() const { return discretization.ValuesPerChannel() * material.Channels(); }
  std::uint64_t TexelBytes() const { return ValuesPerTexel() * BytesPerSample(encoding.type); }
  std::uint64_t ValueIndex(std::uint64_t viewAzimuth, std::uint64_t viewElevation, std::uint64_t alpha,
                           std::uint64_t beta, std::uint32_t channel) const {
    const auto& d = discretization;
    return (((viewAzimuth * d.viewElevations.size() + viewElevation) * d.alphas.size() + alpha) * d.betas.size() +
            beta) *
               material.Channels() +
           channel;
  }
  bool operator==(const OnionBtfHeader&) const = default;
};

class OnionBtfWriter {
 public:
  OnionBtfWriter(const std::string& path, OnionBtfHeader header);
  const OnionBtfHeader& Header() const { return header_; }
  // Appends whole texels of linear floats (converted to the header's encoding).
  void AppendLinear(std::span<const float> values);
  void Commit();

 private:
  OnionBtfHeader header_;
  std::unique_ptr<TexelFileWriter> writer_;
  std::vector<std::byte> scratch_;
};

class OnionBtfReader {
 public:
  explicit OnionBtfReader(const std::string& path);
  const OnionBtfHeader& Header() const { return header_; }
  void ReadLinear(std::uint64_t firstTexel, std::uint64_t count, std::span<float> out);
  // The records of texels firstTexel.. (raw, e.g. a verified block of Container()) as linear floats,
  // with ReadLinear's checks; safe on several threads at once.
  void DecodeLinear(std::span<const std::byte> records, std::uint64_t firstTexel, std::span<float> out) const;
  TexelFileReader& Container() { return *reader_; }

 private:
  void CheckFinite(std::uint64_t firstTexel, std::span<const float> values) const;
  OnionBtfHeader header_;
  std::unique_ptr<TexelFileReader> reader_;
  std::vector<std::byte> scratch_;
};

std::vector<std::byte> EncodeOnionBtfHeader(const OnionBtfHeader& header);
OnionBtfHeader DecodeOnionBtfHeader(const std::string& path, std::span<const std::byte> payload);
void ValidateOnionBtfHeader(const std::string& path, const OnionBtfHeader& header);

}  // namespace btf::format
