// Small valid headers and files shared by the format tests, with fixed-seed sample values.
#pragma once

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/pca_btf.h"
#include "btfcut/formats/temp_btf.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace btf::test {

inline format::TempBtfHeader SmallTempHeader(SampleType type, Transfer transfer = Transfer::kLinear) {
  format::TempBtfHeader h;
  h.material.name = "fixture";
  h.material.source = "format test";
  h.material.width = 5;
  h.material.height = 3;
  h.material.channelNames = {"R", "G", "B"};
  h.material.dynamicRange = type == SampleType::kU8 ? DynamicRange::kLdr : DynamicRange::kHdr;
  h.encoding = SampleEncoding{type, transfer, 2.2f};
  h.views = {{0.0, 0.0}, {0.5, 1.0}};
  h.lights = {{0.0, 0.0}, {0.3, 2.0}, {1.2, 6.0}};
  h.texelsPerBlock = 4;  // several blocks, the last one shorter (15 texels = 4+4+4+3)
  return h;
}

inline format::OnionBtfHeader SmallOnionHeader(SampleType type) {
  format::OnionBtfHeader h;
  h.material.name = "fixture";
  h.material.width = 3;
  h.material.height = 2;
  h.material.channelNames = {"Y", "Cb", "Cr", "IR"};
  h.encoding = SampleEncoding{type, Transfer::kLinear, 2.2f};
  h.discretization.viewAzimuths = {0.0, 3.0};
  h.discretization.viewElevations = {0.1, 0.7, 1.2};
  h.discretization.alphas = {-1.0, 0.0, 1.0};
  h.discretization.betas = {-0.5, 0.5};
  h.resampler = "fixture";
  h.sourceViews = 81;
  h.sourceLights = 80;
  h.texelsPerBlock = 4;
  return h;
}

// A pcaBTF of SmallOnionHeader's material and discretization (4 channels of 3 x 2 texels, 36
// samples): channel c has c components (an empty channel too), fixed-seed codes.
inline format::PcaBtf SmallPcaBtf(std::uint8_t bits) {
  const format::OnionBtfHeader h = SmallOnionHeader(SampleType::kF32);
  format::PcaBtf pca;
  pca.material = h.material;
  pca.discretization = h.discretization;
  pca.compressor = "fixture";
  pca.sourceViews = h.sourceViews;
  pca.sourceLights = h.sourceLights;
  pca.bits = bits;
  std::mt19937 rng(13);
  for (std::uint32_t c = 0; c < h.material.Channels(); ++c) {
    format::PcaChannel channel;
    channel.components = c;
    channel.values = {-1.0f, 2.0f};
    for (std::uint32_t r = 0; r < 1 + 2 * c; ++r) channel.ranges.push_back({-0.5f * float(r), 0.25f + float(r)});
    channel.codes.resize(pca.ChannelCodes(c));
    for (auto& code : channel.codes) code = static_cast<std::uint16_t>(rng() % (1u << bits));
    pca.channels.push_back(channel);
  }
  return pca;
}

// A factor-coded codeBTF (version 4, codec 1) of SmallOnionHeader's material and discretization:
// channel c has c components whose codes need 1, 2 and 4 bytes (c = 1, 2, 3), fixed-seed codes.
inline format::CodeBtf SmallFactorCodeBtf() {
  const format::OnionBtfHeader h = SmallOnionHeader(SampleType::kF32);
  format::CodeBtf code;
  code.material = h.material;
  code.discretization = h.discretization;
  code.compressor = "fixture";
  code.sourceSamplesPerTexel = 81 * 80;
  code.factor.emplace();
  std::mt19937 rng(17);
  const std::int32_t spans[4] = {1, 100, 30000, 100000};  // codes in [-span, span]
  for (std::uint32_t c = 0; c < h.material.Channels(); ++c) {
    factor::CodedChannel ch;
    ch.texels = static_cast<std::uint32_t>(h.material.TexelCount());
    ch.samples = 2 * 3 * 3 * 2;
    ch.step = 0.01 * (c + 1);
    ch.meanMinimum = -0.25f * static_cast<float>(c);
    ch.meanMaximum = 1.0f + static_cast<float>(c);
    for (std::uint32_t s = 0; s < ch.samples; ++s) ch.meanCodes.push_back(static_cast<std::uint8_t>(rng() % 256));
    const auto draw = [&] { return static_cast<std::int32_t>(rng() % (2u * spans[c] + 1)) - spans[c]; };
    for (std::uint32_t k = 0; k < c; ++k) {
      ch.scales.push_back(1e-9f * static_cast<float>(k + 1));
      ch.singularValues.push_back(3.0f / static_cast<float>(k + 1));
    }
    for (std::uint32_t i = 0; i < c * ch.samples; ++i) ch.basisCodes.push_back(draw());
    for (std::uint32_t i = 0; i < c * ch.texels; ++i) ch.coefficientCodes.push_back(draw());
    code.factor->channels.push_back(std::move(ch));
  }
  return code;
}

inline std::vector<float> RandomValues(std::size_t count, float lo, float hi, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  std::vector<float> values(count);
  for (float& v : values) v = dist(rng);
  return values;
}

inline std::vector<char> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteAll(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace btf::test
