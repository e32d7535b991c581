// Bonn file writer of the Synthesizer: render the tensor, (cosine, colour model), then either
// factorise each channel (DFMF: V = right singular vectors, texel factors = X V), all channels
// (FMF), each view after centring (PVF), or chunk it (BDI).
#include "synth/bonn_writer.h"

#include "synth/renderer.h"

#include "btfcut/errors.h"
#include "btfcut/formats/bonn_bdi.h"
#include "btfcut/formats/bonn_dfmf.h"
#include "btfcut/formats/bonn_pvf.h"
#include "pca/bonn_factorise.h"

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

pca::BonnFactorOptions FactorOptionsOf(const BonnOptions& options) {
  return {.components = options.components, .scalarBytes = options.scalarBytes, .directionsInU = options.directionsInU};
}

// A PCA of one view's matrix `x` (rows: the observations, texels or lights): mean over the rows,
// truncated SVD of the centred rows, weights = the centred rows' projections onto the basis.
bonn::PvfView PrincipalComponents(factor::RowMatrix x, const BonnOptions& options) {
  const std::uint32_t components =
      pca::ComponentsWithin(options.components, static_cast<std::size_t>(x.rows()), static_cast<std::size_t>(x.cols()));
  const Eigen::RowVectorXf mean = x.colwise().mean();
  x.rowwise() -= mean;
  const factor::SvdResult svd = factor::TruncatedSvd(x, components, factor::SvdMethod::kAuto);
  const Eigen::MatrixXf weights = x * svd.basis;
  bonn::PvfView view;
  view.scalarBytes = options.scalarBytes;
  view.components = components;
  view.texelsInWeights = options.directionsInU;
  const double observations = std::max<double>(1.0, static_cast<double>(x.rows() - 1));
  for (std::uint32_t k = 0; k < components; ++k) {
    const double s = svd.singularValues(k);
    view.eigenvalues.push_back(static_cast<float>(s * s / observations));
  }
  view.mean.assign(mean.data(), mean.data() + mean.size());
  for (Eigen::Index r = 0; r < svd.basis.rows(); ++r)
    for (std::uint32_t k = 0; k < components; ++k) view.basis.push_back(svd.basis(r, k));
  for (Eigen::Index r = 0; r < weights.rows(); ++r)
    for (std::uint32_t k = 0; k < components; ++k) view.weights.push_back(weights(r, k));
  return view;
}

void WritePvfFile(const std::vector<float>& tensor, const bonn::CommonHeader& header, const BonnOptions& options,
                  const std::string& path) {
  const std::size_t texels = std::size_t{header.width} * header.height;
  const std::size_t channels = header.Channels(), lights = header.lights.size(), views = header.views.size();
  const std::size_t directions = header.Directions();
  if (options.legacyHeader && header.meta.channelNames != std::vector<std::string>{"R", "G", "B"})
    throw Error("the legacy PVF header has no channel names: it holds RGB only");
  if (options.legacyHeader && header.meta.cosineFlag) throw Error("the legacy PVF header has no cosine flag");
  bonn::PvfFile file;
  file.header = header;
  file.legacy = options.legacyHeader;
  file.window = {0, 0, header.width, header.height};
  for (std::size_t v = 0; v < views; ++v) {
    // Rows texels, columns (light, channel); or rows lights, columns (texel, channel).
    const bool texelRows = options.directionsInU;
    factor::RowMatrix x(static_cast<Eigen::Index>(texelRows ? texels : lights),
                        static_cast<Eigen::Index>(texelRows ? lights * channels : texels * channels));
    for (std::size_t t = 0; t < texels; ++t)
      for (std::size_t l = 0; l < lights; ++l)
        for (std::size_t c = 0; c < channels; ++c) {
          const float value = tensor[(t * directions + v * lights + l) * channels + c];
          if (texelRows) {
            x(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(l * channels + c)) = value;
          } else {
            x(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(t * channels + c)) = value;
          }
        }
    file.views.push_back(PrincipalComponents(std::move(x), options));
    file.maxComponents = std::max(file.maxComponents, file.views.back().components);
  }
  bonn::WritePvf(path, file);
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

  if (options.variant == BonnVariant::kPvf) {
    WritePvfFile(tensor, header, options, path);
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
    factor::RowMatrix x(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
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
    file.channels.push_back(pca::FactoriseBtfMatrix(x, FactorOptionsOf(options)));
    file.maxComponents = file.channels[0].components;
    bonn::WriteFmf(path, file);
    return;
  }

  const bool threeChannelModel =
      options.colorModel != bonn::ColorModel::kRgb && options.colorModel != bonn::ColorModel::kLogRgb;
  if (threeChannelModel && channels != 3)
    throw Error(
        fmt::format("colour model {} needs 3 channels, the material has {}", ToString(options.colorModel), channels));
  bonn::ColorDecoding color;
  color.model = options.colorModel;
  color.epsilon = options.logEpsilon;
  if (color.model == bonn::ColorModel::kPca) {
    color.mean = {0.05f, 0.04f, 0.03f};  // a rotation and an offset, so that both are exercised
    color.matrix = {0.8f, 0.6f, 0.0f, -0.6f, 0.8f, 0.0f, 0.0f, 0.0f, 1.0f};
  }
  bonn::Decorrelate(color, static_cast<std::uint32_t>(channels), tensor);

  bonn::DfmfFile file = pca::FactoriseDfmf(header, tensor, FactorOptionsOf(options));
  file.colorModel = static_cast<std::int32_t>(color.model);
  file.colorMean = color.mean;
  file.colorMatrix = color.matrix;
  bonn::WriteDfmf(path, file);
}

}  // namespace btf::synth
