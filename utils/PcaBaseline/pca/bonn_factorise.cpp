// Bonn DFMF factors from the baseline's truncated SVD (no centring: DFMF has no mean).
#include "pca/bonn_factorise.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <functional>

namespace btf::pca {

std::uint32_t ComponentsWithin(std::uint32_t requested, std::size_t rows, std::size_t cols) {
  const auto rank = static_cast<std::uint32_t>(std::min(rows, cols));
  const std::uint32_t components = requested == 0 ? rank : requested;
  if (components > rank)
    throw Error(fmt::format("{} components exceed the rank {} of the BTF matrix", components, rank));
  return components;
}

format::bonn::DfmfChannel FactoriseBtfMatrix(const factor::RowMatrix& x, const BonnFactorOptions& options) {
  const auto rows = static_cast<std::size_t>(x.rows()), cols = static_cast<std::size_t>(x.cols());
  const std::uint32_t components = ComponentsWithin(options.components, rows, cols);
  const factor::SvdResult svd = factor::TruncatedSvd(x, components, factor::SvdMethod::kAuto);
  const Eigen::MatrixXf texelFactors = x * svd.basis;  // U S
  format::bonn::DfmfChannel channel;
  channel.scalarBytes = options.scalarBytes;
  channel.components = components;
  channel.directionsInU = options.directionsInU;
  for (std::uint32_t k = 0; k < components; ++k)
    channel.singularValues.push_back(static_cast<float>(svd.singularValues(k)));
  channel.directions.reserve(cols * components);
  for (std::size_t d = 0; d < cols; ++d)
    for (std::uint32_t k = 0; k < components; ++k)
      channel.directions.push_back(svd.basis(static_cast<Eigen::Index>(d), k));
  channel.texels.reserve(rows * components);
  for (std::size_t t = 0; t < rows; ++t)
    for (std::uint32_t k = 0; k < components; ++k)
      channel.texels.push_back(texelFactors(static_cast<Eigen::Index>(t), k));
  return channel;
}

format::bonn::DfmfFile FactoriseDfmf(const format::bonn::CommonHeader& header, std::span<const float> tensor,
                                     const BonnFactorOptions& options, const std::function<void()>& onChannel) {
  const std::size_t texels = std::size_t{header.width} * header.height;
  const std::size_t channels = header.Channels(), directions = header.Directions();
  BTF_CHECK_EQ(tensor.size(), texels * directions * channels);
  format::bonn::DfmfFile file;
  file.header = header;
  file.window = {0, 0, header.width, header.height};
  factor::RowMatrix x(static_cast<Eigen::Index>(texels), static_cast<Eigen::Index>(directions));
  for (std::size_t c = 0; c < channels; ++c) {
    for (std::size_t t = 0; t < texels; ++t)
      for (std::size_t d = 0; d < directions; ++d)
        x(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(d)) = tensor[(t * directions + d) * channels + c];
    file.channels.push_back(FactoriseBtfMatrix(x, options));
    if (onChannel) onChannel();
  }
  file.maxComponents = file.channels[0].components;
  return file;
}

}  // namespace btf::pca
