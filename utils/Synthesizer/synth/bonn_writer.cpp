// Bonn file writer of the Synthesizer: render the tensor, (cosine, colour model), then either
// factorise each channel (DFMF: V = right singular vectors, texel factors = X V) or chunk it (BDI).
#include "synth/bonn_writer.h"

#include "synth/renderer.h"

#include "btfcut/errors.h"
#include "btfcut/formats/bonn_bdi.h"
#include "btfcut/formats/bonn_dfmf.h"
#include "pca/truncated_svd.h"

#include <Imath/half.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace btf::synth {
namespace {

namespace bonn = format::bonn;

bonn::CommonHeader HeaderOf(const Material& m, bool cosineFlag) {
  bonn::CommonHeader h;
  h.meta.measurementSetup = "btfcut synthesizer";
  h.meta.imageSensor = "none (rendered)";
  h.meta.lightSource = "point light";
  h.meta.ppmm = 1.0f;
  h.meta.cosineFlag = cosineFlag;
  h.meta.xml = "<material name=\"" + m.name + "\"/>";
  h.meta.channelNames.clear();
  for (int c = 0; c < m.channels; ++c) {
    h.meta.channelNames.push_back(m.channels == 3 ? std::string(1, "RGB"[c]) : fmt::format("S{}", c));
  }
  h.views = m.views;
  h.lights = m.lights;
  h.width = static_cast<std::uint32_t>(m.width);
  h.height = static_cast<std::uint32_t>(m.height);
  return h;
}

// One truncated SVD without centring: `x` (rows: texels, or (texel, channel) pairs) ~ (x V) V^T,
// V = the right singular vectors over the columns (directions, or (direction, channel) pairs).
bonn::DfmfChannel Factorise(const pca::RowMatrix& x, const BonnOptions& options) {
  const auto rows = static_cast<std::size_t>(x.rows()), cols = static_cast<std::size_t>(x.cols());
  const auto rank = static_cast<std::uint32_t>(std::min(rows, cols));
  const std::uint32_t components = options.components == 0 ? rank : options.components;
  if (components > rank) throw Error(fmt::format("{} components exceed the rank {} of the BTF matrix", components, rank));
  const pca::SvdResult svd = pca::TruncatedSvd(x, components, pca::SvdMethod::kAuto);
  const Eigen::MatrixXf texelFactors = x * svd.basis;  // U S
  bonn::DfmfChannel channel;
  channel.scalarBytes = options.scalarBytes;
  channel.components = components;
  channel.directionsInU = options.directionsInU;
  for (std::uint32_t k = 0; k < components; ++k) channel.singularValues.push_back(static_cast<float>(svd.singularValues(k)));
  for (std::size_t d = 0; d < cols; ++d)
    for (std::uint32_t k = 0; k < components; ++k) channel.directions.push_back(svd.basis(static_cast<Eigen::Index>(d), k));
  for (std::size_t t = 0; t < rows; ++t)
    for (std::uint32_t k = 0; k < components; ++k) channel.texels.push_back(texelFactors(static_cast<Eigen::Index>(t), k));
  return channel;
}

}  // namespace

std::vector<float> RenderTensor(const Material& m, int threads) {
  const Renderer renderer(m);
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  const std::size_t lights = m.lights.size(), views = m.views.size(), channels = static_cast<std::size_t>(m.channels);
  const std::size_t perTexel = views * lights * channels;
  const auto scale = static_cast<float>(m.output.LightScale());
  std::vector<float> tensor(texels * perTexel);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    std::vector<float> image(texels * channels);
    for (std::size_t l = next++; l < lights; l = next++) {
      const LightState light = renderer.PrepareLight(m.lights[l]);
      for (std::size_t v = 0; v < views; ++v) {
        renderer.Render(m.views[v], light, image);
        for (std::size_t t = 0; t < texels; ++t)
          for (std::size_t c = 0; c < channels; ++c)
            tensor[t * perTexel + (v * lights + l) * channels + c] = image[t * channels + c] * scale;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return tensor;
}

void WriteBonnFile(const Material& m, const BonnOptions& options, const std::string& path, int threads) {
  std::vector<float> tensor = RenderTensor(m, threads);
  bonn::CommonHeader header = HeaderOf(m, options.cosineFlag);
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  const std::size_t channels = header.Channels();
  const std::size_t directions = header.Directions();
  const std::size_t lights = header.lights.size();
  if (options.cosineFlag) {
    for (std::size_t i = 0; i < tensor.size(); ++i)
      tensor[i] *= static_cast<float>(std::cos(header.lights[(i / channels) % lights].elevation));
  }

  if (options.variant == BonnVariant::kBdi) {
    std::vector<std::uint8_t> mask = options.mask.empty() ? std::vector<std::uint8_t>(texels, 1) : options.mask;
    if (mask.size() != texels) throw Error(fmt::format("BDI mask has {} entries, expected {}", mask.size(), texels));
    std::vector<std::uint16_t> halves(tensor.size());
    for (std::size_t i = 0; i < tensor.size(); ++i) halves[i] = Imath::half(tensor[i]).bits();
    bonn::WriteBdi(path, header, options.scanLinesPerChunk, mask, halves);
    return;
  }

  if (options.variant == BonnVariant::kFmf) {
    if (options.logDynamicRange)
      for (float& v : tensor) v = std::log(v + static_cast<float>(options.logEpsilon));
    bonn::DfmfFile file;
    file.header = header;
    file.window = {0, 0, header.width, header.height};
    file.channelsInRows = true;
    file.logDynamicRange = options.logDynamicRange;
    // Rows texels, columns (direction, channel) - the tempBTF record - or rows (texel, channel),
    // columns directions.
    const std::size_t rows = options.directionsInU ? texels : texels * channels;
    const std::size_t cols = options.directionsInU ? directions * channels : directions;
    pca::RowMatrix x(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (std::size_t t = 0; t < texels; ++t)
      for (std::size_t d = 0; d < directions; ++d)
        for (std::size_t c = 0; c < channels; ++c) {
          const float v = tensor[(t * directions + d) * channels + c];
          if (options.directionsInU) {
            x(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(d * channels + c)) = v;
          } else {
            x(static_cast<Eigen::Index>(t * channels + c), static_cast<Eigen::Index>(d)) = v;
          }
        }
    file.channels.push_back(Factorise(x, options));
    file.maxComponents = file.channels[0].components;
    bonn::WriteFmf(path, file);
    return;
  }

  const bool threeChannelModel =
      options.colorModel != bonn::ColorModel::kRgb && options.colorModel != bonn::ColorModel::kLogRgb;
  if (threeChannelModel && channels != 3)
    throw Error(fmt::format("colour model {} needs 3 channels, the material has {}", ToString(options.colorModel), channels));
  bonn::ColorDecoding color;
  color.model = options.colorModel;
  color.epsilon = options.logEpsilon;
  if (color.model == bonn::ColorModel::kPca) {
    color.mean = {0.05f, 0.04f, 0.03f};  // a rotation and an offset, so that both are exercised
    color.matrix = {0.8f, 0.6f, 0.0f, -0.6f, 0.8f, 0.0f, 0.0f, 0.0f, 1.0f};
  }
  bonn::Decorrelate(color, static_cast<std::uint32_t>(channels), tensor);

  bonn::DfmfFile file;
  file.header = header;
  file.colorModel = static_cast<std::int32_t>(color.model);
  file.colorMean = color.mean;
  file.colorMatrix = color.matrix;
  file.window = {0, 0, header.width, header.height};
  for (std::size_t c = 0; c < channels; ++c) {
    pca::RowMatrix x(static_cast<Eigen::Index>(texels), static_cast<Eigen::Index>(directions));
    for (std::size_t t = 0; t < texels; ++t)
      for (std::size_t d = 0; d < directions; ++d) x(t, d) = tensor[(t * directions + d) * channels + c];
    file.channels.push_back(Factorise(x, options));
  }
  file.maxComponents = file.channels[0].components;
  bonn::WriteDfmf(path, file);
}

}  // namespace btf::synth
