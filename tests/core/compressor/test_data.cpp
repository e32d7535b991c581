// Synthetic onionBTF data for the Compressor tests: exact values, fixed, no randomness beyond a
// fixed-seed texture pattern.
#include "test_data.h"

#include "compress/compressor.h"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

namespace btf::test {

SyntheticOnion WriteSyntheticOnion(const std::string& path, std::uint32_t width, std::uint32_t height,
                                   const std::uint32_t (&counts)[4], std::uint32_t channels, bool hdr,
                                   std::uint32_t sourceViews, std::uint32_t sourceLights) {
  SyntheticOnion s;
  auto& h = s.header;
  h.material.name = "synthetic";
  h.material.source = "tests/core/compressor";
  h.material.width = width;
  h.material.height = height;
  const char* names[] = {"R", "G", "B"};
  for (std::uint32_t c = 0; c < channels; ++c)
    h.material.channelNames.push_back(channels == 3 ? names[c] : fmt::format("band{}", c));
  h.material.colorSpace = channels == 3 ? "linear-rec709" : "spectral";
  h.material.dynamicRange = hdr ? DynamicRange::kHdr : DynamicRange::kLdr;
  h.encoding.type = SampleType::kF32;
  const double pi = std::numbers::pi;
  for (std::uint32_t i = 0; i < counts[0]; ++i) h.discretization.viewAzimuths.push_back(2 * pi * i / counts[0]);
  for (std::uint32_t i = 0; i < counts[1]; ++i) h.discretization.viewElevations.push_back(pi / 2 * i / counts[1]);
  for (std::uint32_t i = 0; i < counts[2]; ++i) h.discretization.alphas.push_back(-pi / 2 + pi * (i + 0.5) / counts[2]);
  for (std::uint32_t i = 0; i < counts[3]; ++i) h.discretization.betas.push_back(-pi / 2 + pi * (i + 0.5) / counts[3]);
  h.resampler = "synthetic";
  h.sourceViews = sourceViews;
  h.sourceLights = sourceLights;
  const std::uint64_t perTexel = h.ValuesPerTexel();
  s.values.resize(perTexel * width * height);
  // Three materials on a 2x2-texel checker; each texel is albedo x one smooth lobe.
  const float albedo[3][3] = {{0.8f, 0.5f, 0.3f}, {0.4f, 0.45f, 0.5f}, {0.2f, 0.6f, 0.25f}};
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint32_t kind = ((x / 2) + (y / 2)) % 3;
      float* texel = &s.values[(std::uint64_t{y} * width + x) * perTexel];
      for (std::uint32_t a = 0; a < counts[0]; ++a)
        for (std::uint32_t e = 0; e < counts[1]; ++e)
          for (std::uint32_t al = 0; al < counts[2]; ++al)
            for (std::uint32_t b = 0; b < counts[3]; ++b) {
              const double lobe = 0.25 + 0.7 * std::cos(h.discretization.alphas[al]) *
                                             std::cos(h.discretization.betas[b]) *
                                             (0.8 + 0.2 * std::cos(h.discretization.viewElevations[e]));
              for (std::uint32_t c = 0; c < channels; ++c) {
                double v = lobe * albedo[kind][c % 3] * (1.0 + 0.05 * (c / 3));
                if (hdr) v = std::pow(10.0, -4.0 + 8.0 * v);  // 1e-4 .. 1e4
                texel[h.ValueIndex(a, e, al, b, c)] = static_cast<float>(v);
              }
            }
    }
  }
  format::OnionBtfWriter writer(path, h);
  writer.AppendLinear(s.values);
  writer.Commit();
  s.header = writer.Header();
  return s;
}

config::Document CompressorDocument(const std::string& body, const std::vector<std::string>& args) {
  const std::string xml = "<BTFCut version=\"1.0\"><Compressor>\n" + body + "\n</Compressor></BTFCut>\n";
  return config::Document::Parse(xml, "test.xml", config::Markers::FromEnvironment(args));
}

compress::CompressorConfig ParseCompressorConfig(const config::Document& document,
                                                 const std::vector<std::string>& args) {
  const config::Node root = document.Tool("Compressor");
  compress::CompressorConfig c = compress::ReadCompressorConfig(root, args);
  root.CheckAllUsed();
  return c;
}

std::string Hfm10Pipeline(double threshold, double luminanceRange) {
  return fmt::format(R"(<Pipeline root="P4">
  <CompareUnit id="ssim" type="SSIM"/>
  <CompareUnit id="ssimScaling" type="SSIMScaling"/>
  <CompareUnit id="lum" type="SSIM" range="{1}"/>
  <CompareUnit id="lumScaling" type="SSIMScaling" range="{1}"/>
  <Node id="P4" type="FindOrSplit" compare="ssimScaling" child="P3" threshold="{0}"/>
  <Node id="P3" type="FindOrSplit" compare="ssimScaling" child="M" threshold="{0}"/>
  <Node id="M" type="FindOrPass" compare="ssimScaling" child="YCC" threshold="{0}"/>
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels"><Output channels="1" target="P2"/><Output channels="2" target="I2"/></Node>
  <Node id="P2" type="FindOrSplit" compare="lum" child="P1" threshold="{0}"/>
  <Node id="P1" type="FindOrSave" compare="lumScaling" threshold="{0}"/>
  <Node id="I2" type="FindOrSplit" compare="ssim" child="I1" threshold="{0}"/>
  <Node id="I1" type="FindOrSave" compare="ssim" threshold="{0}"/>
</Pipeline>)",
                     threshold, luminanceRange);
}

std::string BlockHfm10Pipeline(double threshold, const std::string& attributes) {
  std::string p = Hfm10Pipeline(threshold);
  for (const std::string from : {"type=\"SSIMScaling\"", "type=\"SSIM\""}) {
    const std::string to = (from == "type=\"SSIM\"" ? "type=\"BlockSSIM\"" : "type=\"BlockSSIMScaling\"") + attributes;
    for (std::size_t at = p.find(from); at != std::string::npos; at = p.find(from, at + to.size()))
      p.replace(at, from.size(), to);
  }
  return p;
}

void CompressStoppingAfter(const compress::CompressorConfig& config, std::uint64_t stopAfter) {
  compress::CpuBackend cpu;
  std::uint64_t done = 0;
  compress::Compress(config, cpu, nullptr, [&](compress::Pipeline&, std::uint64_t) {
    if (stopAfter && ++done == stopAfter) throw StopRun{};
  });
}

}  // namespace btf::test
