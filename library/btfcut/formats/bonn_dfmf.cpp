// DFMF reading (header, colour model, per-channel factors; only the texels of a window) and writing.
#include "btfcut/formats/bonn_dfmf.h"

#include "btfcut/formats/bonn_factor_io.h"

#include <cmath>

namespace btf::format::bonn {
namespace {

constexpr std::uint32_t kMaxComponents = 100000;

// `fold` is 1 for DFMF and the channel count for FMF, whose rows pair a direction or a texel with
// each channel.
void ReadFactors(io::FileCursor& in, const CommonHeader& h, std::uint32_t maxComponents, std::uint32_t fold,
                 const std::string& where, const TexelWindow& window, DfmfChannel& channel) {
  channel.scalarBytes = GetScalarSize(in, where);
  channel.components = in.GetU32InRange("component count", 1, maxComponents);
  const std::uint32_t rows = in.Get<std::uint32_t>("U rows");
  const std::uint32_t cols = in.Get<std::uint32_t>("SxV rows");
  const std::uint64_t directions = h.Directions(), texels = std::uint64_t{h.width} * h.height;
  std::uint64_t directionRows = directions, rowsPerTexel = 1;
  if (rows == directions * fold && cols == texels) {
    channel.directionsInU = true;
    directionRows = directions * fold;
  } else if (rows == texels * fold && cols == directions) {
    channel.directionsInU = false;
    rowsPerTexel = fold;
  } else {
    throw DataError(in.Path(), "U rows",
                    fmt::format("{}: U has {} rows, S*V {}; expected {} and {} or {} and {} (views x lights{}, "
                                "width x height)",
                                where, rows, cols, directions * fold, texels, texels * fold, directions,
                                fold > 1 ? fmt::format(" x {} channels on one side", fold) : ""));
  }
  const std::uint64_t k = channel.components, sb = channel.scalarBytes;
  in.Need((k + (std::uint64_t{rows} + cols) * k) * sb, "factor matrices");
  channel.singularValues.clear();
  ReadScalars(in, k, channel.scalarBytes, "singular values", channel.singularValues);

  const auto readDirections = [&] {
    channel.directions.clear();
    channel.directions.reserve(directionRows * k);
    ReadScalars(in, directionRows * k, channel.scalarBytes, "direction factors", channel.directions);
  };
  const auto readTexels = [&] {
    const std::uint64_t base = in.Offset(), rowScalars = rowsPerTexel * k;
    channel.texels.clear();
    channel.texels.reserve(window.Texels() * rowScalars);
    for (std::uint32_t y = window.y; y < window.y + window.height; ++y) {
      in.SeekTo(base + (std::uint64_t{y} * h.width + window.x) * rowScalars * sb);
      ReadScalars(in, window.width * rowScalars, channel.scalarBytes, "texel factors", channel.texels);
    }
    in.SeekTo(base + texels * rowScalars * sb);
  };
  if (channel.directionsInU) {
    readDirections();
    readTexels();
  } else {
    readTexels();
    readDirections();
  }
}

// The signature (of `expected`), the common header, then `body`.
template <typename Body>
DfmfFile ReadFactorised(const std::string& path, Variant expected, Body&& body) {
  io::FileCursor in(path);
  const Signature signature = ExpectSignature(in, expected);
  DfmfFile file;
  ReadCommonHeaderAndBody(in, signature, file.header, [&] { body(in, signature, file); });
  return file;
}

void PutFactors(io::ByteWriter& out, const DfmfChannel& channel) {
  const std::uint64_t directionRows = channel.directions.size() / channel.components;
  const std::uint64_t texelRows = channel.texels.size() / channel.components;
  out.Put<std::uint8_t>(channel.scalarBytes);
  out.Put<std::uint32_t>(channel.components);
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(channel.directionsInU ? directionRows : texelRows));
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(channel.directionsInU ? texelRows : directionRows));
  for (float s : channel.singularValues) PutScalar(out, s, channel.scalarBytes);
  const auto& first = channel.directionsInU ? channel.directions : channel.texels;
  const auto& second = channel.directionsInU ? channel.texels : channel.directions;
  for (float v : first) PutScalar(out, v, channel.scalarBytes);
  for (float v : second) PutScalar(out, v, channel.scalarBytes);
}

void ReadDfmfBody(io::FileCursor& in, DfmfFile& file, const TexelWindow& window) {
  const CommonHeader& h = file.header;
  file.window = window;
  file.maxComponents = in.GetU32InRange("component count", 1, kMaxComponents);
  file.colorModel = in.Get<std::int32_t>("color model");
  if (!IsSupportedColorModel(file.colorModel)) {
    throw DataError(in.Path(), "color model",
                    fmt::format("is {}; supported: 0 (RGB), 1 (YUV), 3 (PCA), 4 (YCoCg), 9 (Ylog UV), 10 (Ylog Ulog "
                                "Vlog), 11 (Ylog U/Y V/Y), 12 (log RGB)",
                                file.colorModel));
  }
  const auto model = static_cast<ColorModel>(file.colorModel);
  if (model != ColorModel::kRgb && model != ColorModel::kLogRgb && h.Channels() != 3) {
    throw DataError(in.Path(), "color model",
                    fmt::format("{} needs 3 channels, the file has {}", ToString(model), h.Channels()));
  }
  for (float& m : file.colorMean) m = in.Get<float>("color mean");
  for (float& m : file.colorMatrix) m = in.Get<float>("color transformation matrix");
  for (float v : file.colorMatrix)
    if (model == ColorModel::kPca && !std::isfinite(v))
      throw DataError(in.Path(), "color transformation matrix", "holds a value that is not finite");
  file.channels.assign(h.Channels(), {});
  for (std::uint32_t c = 0; c < h.Channels(); ++c)
    ReadFactors(in, h, file.maxComponents, 1, fmt::format("channel {}", c), window, file.channels[c]);
  ExpectEnd(in);
}

void ReadFmfBody(io::FileCursor& in, const Signature& signature, DfmfFile& file, const TexelWindow& window) {
  file.window = window;
  file.channelsInRows = true;
  file.logDynamicRange = false;
  if (signature.extraField) {
    const auto version = in.Get<std::uint8_t>("header version");
    if (version > 2) throw DataError(in.Path(), "header version", fmt::format("is {}, expected 0..2", version));
    if (version >= 1) file.logDynamicRange = in.Get<std::uint32_t>("dynamic range reduction") != 0;
    if (version >= 2) {
      const std::uint32_t rows = in.GetU32InRange("height map rows", 0, kMaxExtent);
      const std::uint32_t cols = in.GetU32InRange("height map columns", 0, kMaxExtent);
      in.Skip(std::uint64_t{rows} * cols * 2, "height map");  // resampled geometry; unused here
    }
  }
  file.maxComponents = in.GetU32InRange("component count", 1, kMaxComponents);
  file.channels.assign(1, {});
  ReadFactors(in, file.header, file.maxComponents, file.header.Channels(), "factors", window, file.channels[0]);
  ExpectEnd(in);
}

}  // namespace

TexelWindow WindowOf(const std::string& path, const CommonHeader& h, const std::optional<TexelWindow>& requested) {
  const TexelWindow window = requested.value_or(TexelWindow{0, 0, h.width, h.height});
  CheckWindow(path, h, window);
  return window;
}

void CheckWindow(const std::string& path, const CommonHeader& header, const TexelWindow& w) {
  if (w.width == 0 || w.height == 0 || std::uint64_t{w.x} + w.width > header.width ||
      std::uint64_t{w.y} + w.height > header.height) {
    throw DataError(path, "crop",
                    fmt::format("window x {} y {} width {} height {} does not lie inside the file's {} x {} texels",
                                w.x, w.y, w.width, w.height, header.width, header.height));
  }
}

DfmfFile ReadDfmf(const std::string& path, std::optional<TexelWindow> window) {
  return ReadFactorised(path, Variant::kDfmf, [&](io::FileCursor& in, const Signature&, DfmfFile& file) {
    ReadDfmfBody(in, file, WindowOf(path, file.header, window));
  });
}

DfmfFile ReadFmf(const std::string& path, std::optional<TexelWindow> window) {
  return ReadFactorised(path, Variant::kFmf, [&](io::FileCursor& in, const Signature& signature, DfmfFile& file) {
    ReadFmfBody(in, signature, file, WindowOf(path, file.header, window));
  });
}

void WriteDfmf(const std::string& path, const DfmfFile& file) {
  io::ByteWriter out;
  PutCommonHeader(out, "!DFMF08FCR", file.header);
  out.Put<std::uint32_t>(file.maxComponents);
  out.Put<std::int32_t>(file.colorModel);
  for (float m : file.colorMean) out.Put<float>(m);
  for (float m : file.colorMatrix) out.Put<float>(m);
  for (const DfmfChannel& channel : file.channels) PutFactors(out, channel);
  CommitBytes(path, out);
}

void WriteFmf(const std::string& path, const DfmfFile& file) {
  BTF_CHECK(file.channelsInRows && file.channels.size() == 1);
  io::ByteWriter out;
  PutCommonHeader(out, "!FMF12FCER", file.header);
  out.Put<std::uint8_t>(1);  // header version: the reduction method follows, no height map
  out.Put<std::uint32_t>(file.logDynamicRange ? 1 : 0);
  out.Put<std::uint32_t>(file.maxComponents);
  PutFactors(out, file.channels[0]);
  CommitBytes(path, out);
}

}  // namespace btf::format::bonn
