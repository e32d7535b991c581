// DFMF reading (header, colour model, per-channel factors; only the texels of a window) and writing.
#include "btfcut/formats/bonn_dfmf.h"

#include "btfcut/io/atomic_file.h"

#include <Imath/half.h>

#include <cmath>
#include <cstring>

namespace btf::format::bonn {
namespace {

constexpr std::uint32_t kMaxComponents = 100000;

float ScalarAt(const std::byte* p, std::uint8_t scalarBytes) {
  switch (scalarBytes) {
    case 2: {
      std::uint16_t bits;
      std::memcpy(&bits, p, 2);
      Imath::half h;
      h.setBits(bits);
      return static_cast<float>(h);
    }
    case 4: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    default: {
      double d;
      std::memcpy(&d, p, 8);
      return static_cast<float>(d);
    }
  }
}

// Appends `count` scalars read at the cursor to `out`.
void ReadScalars(io::FileCursor& in, std::uint64_t count, std::uint8_t scalarBytes, const char* field,
                 std::vector<float>& out) {
  std::vector<std::byte> raw(count * scalarBytes);
  in.ReadBytes(raw, field);
  for (std::uint64_t i = 0; i < count; ++i) out.push_back(ScalarAt(raw.data() + i * scalarBytes, scalarBytes));
}

void PutScalar(io::ByteWriter& out, float value, std::uint8_t scalarBytes) {
  if (scalarBytes == 2) {
    out.Put<std::uint16_t>(Imath::half(value).bits());
  } else if (scalarBytes == 4) {
    out.Put<float>(value);
  } else {
    out.Put<double>(value);
  }
}

void ReadChannel(io::FileCursor& in, const DfmfFile& file, std::uint32_t c, const TexelWindow& window,
                 DfmfChannel& channel) {
  const CommonHeader& h = file.header;
  const std::string where = fmt::format("channel {}", c);
  channel.scalarBytes = in.Get<std::uint8_t>("scalar size");
  if (channel.scalarBytes != 2 && channel.scalarBytes != 4 && channel.scalarBytes != 8) {
    throw DataError(in.Path(), "scalar size",
                    fmt::format("{}: is {}, expected 2 (half), 4 (float) or 8 (double)", where, channel.scalarBytes));
  }
  channel.components = in.GetU32InRange("component count", 1, file.maxComponents);
  const std::uint32_t rows = in.Get<std::uint32_t>("U rows");
  const std::uint32_t cols = in.Get<std::uint32_t>("SxV rows");
  const std::uint64_t directions = h.Directions(), texels = std::uint64_t{h.width} * h.height;
  if (rows == directions && cols == texels) {
    channel.directionsInU = true;
  } else if (rows == texels && cols == directions) {
    channel.directionsInU = false;
  } else {
    throw DataError(in.Path(), "U rows",
                    fmt::format("{}: U is {} x {}, S*V {} x {}; expected one of them to have {} rows (views x "
                                "lights) and the other {} (width x height)",
                                where, rows, channel.components, cols, channel.components, directions, texels));
  }
  const std::uint64_t k = channel.components, sb = channel.scalarBytes;
  in.Need((k + (std::uint64_t{rows} + cols) * k) * sb, "factor matrices");
  channel.singularValues.clear();
  ReadScalars(in, k, channel.scalarBytes, "singular values", channel.singularValues);

  const auto readDirections = [&] {
    channel.directions.clear();
    channel.directions.reserve(directions * k);
    ReadScalars(in, directions * k, channel.scalarBytes, "direction factors", channel.directions);
  };
  const auto readTexels = [&] {
    const std::uint64_t base = in.Offset();
    channel.texels.clear();
    channel.texels.reserve(window.Texels() * k);
    for (std::uint32_t y = window.y; y < window.y + window.height; ++y) {
      in.SeekTo(base + (std::uint64_t{y} * h.width + window.x) * k * sb);
      ReadScalars(in, window.width * k, channel.scalarBytes, "texel factors", channel.texels);
    }
    in.SeekTo(base + texels * k * sb);
  };
  if (channel.directionsInU) {
    readDirections();
    readTexels();
  } else {
    readTexels();
    readDirections();
  }
}

void ReadBody(io::FileCursor& in, DfmfFile& file, const std::optional<TexelWindow>& requested,
              std::uint32_t floatsPerRotation) {
  ReadRotations(in, file.header, floatsPerRotation);
  const CommonHeader& h = file.header;
  file.window = requested.value_or(TexelWindow{0, 0, h.width, h.height});
  CheckWindow(in.Path(), h, file.window);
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
  for (std::uint32_t c = 0; c < h.Channels(); ++c) ReadChannel(in, file, c, file.window, file.channels[c]);
  if (in.Remaining() != 0) {
    throw DataError(in.Path(), "",
                    fmt::format("{} bytes follow the last channel's factors (expected the end of the file)",
                                in.Remaining()));
  }
}

}  // namespace

void CheckWindow(const std::string& path, const CommonHeader& header, const TexelWindow& w) {
  if (w.width == 0 || w.height == 0 || std::uint64_t{w.x} + w.width > header.width ||
      std::uint64_t{w.y} + w.height > header.height) {
    throw DataError(path, "crop",
                    fmt::format("window x {} y {} width {} height {} does not lie inside the file's {} x {} texels",
                                w.x, w.y, w.width, w.height, header.width, header.height));
  }
}

DfmfFile ReadDfmf(const std::string& path, std::optional<TexelWindow> window) {
  io::FileCursor in(path);
  const Signature signature = ReadSignature(in);
  if (signature.variant != Variant::kDfmf) {
    throw DataError(path, "signature", fmt::format("'{}' is a {} file, expected DFMF", signature.text,
                                                   ToString(signature.variant)));
  }
  DfmfFile file;
  ReadMetaData(in, file.header.meta);
  ReadSampling(in, file.header);
  ReadExtent(in, file.header);
  // btflib writes 9 floats per rotation; if the rest does not fit, try the 3 its readers assume.
  const std::uint64_t rotationsAt = in.Offset();
  try {
    ReadBody(in, file, window, 9);
  } catch (const DataError& first) {
    in.SeekTo(rotationsAt);
    try {
      ReadBody(in, file, window, 3);
    } catch (const DataError&) {
      throw first;
    }
  }
  return file;
}

void WriteDfmf(const std::string& path, const DfmfFile& file) {
  io::ByteWriter out;
  const char* signature = "!DFMF08FCR";
  out.PutBytes(std::as_bytes(std::span(signature, std::strlen(signature))));
  PutMetaData(out, file.header.meta);
  PutSamplingAndExtent(out, file.header);
  PutRotations(out, file.header);
  out.Put<std::uint32_t>(file.maxComponents);
  out.Put<std::int32_t>(file.colorModel);
  for (float m : file.colorMean) out.Put<float>(m);
  for (float m : file.colorMatrix) out.Put<float>(m);
  for (const DfmfChannel& channel : file.channels) {
    const std::uint64_t directions = channel.directions.size() / channel.components;
    const std::uint64_t texels = channel.texels.size() / channel.components;
    out.Put<std::uint8_t>(channel.scalarBytes);
    out.Put<std::uint32_t>(channel.components);
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(channel.directionsInU ? directions : texels));
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(channel.directionsInU ? texels : directions));
    for (float s : channel.singularValues) PutScalar(out, s, channel.scalarBytes);
    const auto& first = channel.directionsInU ? channel.directions : channel.texels;
    const auto& second = channel.directionsInU ? channel.texels : channel.directions;
    for (float v : first) PutScalar(out, v, channel.scalarBytes);
    for (float v : second) PutScalar(out, v, channel.scalarBytes);
  }
  io::AtomicFile target(path);
  target.Write(out.Bytes());
  target.Commit();
}

}  // namespace btf::format::bonn
