// PVF reading (current and legacy header, per-view PCA factors; only the texels of a window) and
// writing.
#include "btfcut/formats/bonn_pvf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/bonn_factor_io.h"

#include <cstring>

namespace btf::format::bonn {
namespace {

constexpr std::uint32_t kMaxComponents = 100000;

// Reads `rowsPerTexel * K` scalars for each texel of `window` from a block holding them for every
// texel of `h` (texel index y * width + x), and leaves the cursor after the block.
void ReadWindowRows(io::FileCursor& in, const CommonHeader& h, const TexelWindow& window, std::uint64_t rowScalars,
                    std::uint8_t scalarBytes, const char* field, std::vector<float>& out) {
  const std::uint64_t base = in.Offset();
  out.clear();
  out.reserve(window.Texels() * rowScalars);
  for (std::uint32_t y = window.y; y < window.y + window.height; ++y) {
    in.SeekTo(base + (std::uint64_t{y} * h.width + window.x) * rowScalars * scalarBytes);
    ReadScalars(in, std::uint64_t{window.width} * rowScalars, scalarBytes, field, out);
  }
  in.SeekTo(base + std::uint64_t{h.width} * h.height * rowScalars * scalarBytes);
}

void ReadView(io::FileCursor& in, const CommonHeader& h, std::uint32_t v, const TexelWindow& window, PvfView& view) {
  const std::string where = fmt::format("view {}", v);
  view.scalarBytes = GetScalarSize(in, where);
  view.components = in.GetU32InRange("component count", 1, kMaxComponents);
  const std::uint32_t weightRows = in.Get<std::uint32_t>("weight rows");
  const std::uint32_t basisRows = in.Get<std::uint32_t>("mean size");
  const std::uint64_t channels = h.Channels(), lights = h.lights.size();
  const std::uint64_t texels = std::uint64_t{h.width} * h.height;
  // btflib tests the light-field layout first, so a file where both fit reads as that.
  if (basisRows == channels * lights && weightRows == texels) {
    view.texelsInWeights = true;
  } else if (basisRows == channels * texels && weightRows == lights) {
    view.texelsInWeights = false;
  } else {
    throw DataError(in.Path(), "mean size",
                    fmt::format("{}: the mean has {} entries and the weights {} rows; expected {} and {} (lights x "
                                "channels, width x height) or {} and {} (width x height x channels, lights)",
                                where, basisRows, weightRows, channels * lights, texels, channels * texels, lights));
  }
  const std::uint64_t k = view.components, sb = view.scalarBytes;
  in.Need((k + basisRows + (std::uint64_t{basisRows} + weightRows) * k) * sb, "view factors");
  view.eigenvalues.clear();
  ReadScalars(in, k, view.scalarBytes, "eigenvalues", view.eigenvalues);
  if (view.texelsInWeights) {
    view.mean.clear();
    ReadScalars(in, basisRows, view.scalarBytes, "mean", view.mean);
    view.basis.clear();
    ReadScalars(in, std::uint64_t{basisRows} * k, view.scalarBytes, "principal components", view.basis);
    ReadWindowRows(in, h, window, k, view.scalarBytes, "weights", view.weights);
  } else {
    ReadWindowRows(in, h, window, channels, view.scalarBytes, "mean", view.mean);
    ReadWindowRows(in, h, window, channels * k, view.scalarBytes, "principal components", view.basis);
    view.weights.clear();
    ReadScalars(in, std::uint64_t{weightRows} * k, view.scalarBytes, "weights", view.weights);
  }
}

// The slot count is read by the caller: the legacy header stores it before the sampling.
void ReadViews(io::FileCursor& in, std::uint32_t slots, const std::optional<TexelWindow>& requested, PvfFile& file) {
  const CommonHeader& h = file.header;
  if (slots != h.views.size()) {
    throw DataError(
        in.Path(), "view slot count",
        fmt::format("is {}, the sampling has {} views (one factorisation per view)", slots, h.views.size()));
  }
  file.window = WindowOf(in.Path(), h, requested);
  file.views.assign(slots, {});
  for (std::uint32_t v = 0; v < slots; ++v) ReadView(in, h, v, file.window, file.views[v]);
  ExpectEnd(in);
}

void PutView(io::ByteWriter& out, const PvfView& view) {
  const std::uint64_t k = view.components;
  out.Put<std::uint8_t>(view.scalarBytes);
  out.Put<std::uint32_t>(view.components);
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(view.weights.size() / k));
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(view.mean.size()));
  for (const auto* block : {&view.eigenvalues, &view.mean, &view.basis, &view.weights})
    for (float value : *block) PutScalar(out, value, view.scalarBytes);
}

}  // namespace

PvfFile ReadPvf(const std::string& path, std::optional<TexelWindow> window) {
  io::FileCursor in(path);
  const Signature signature = ExpectSignature(in, Variant::kPvf);
  PvfFile file;
  // btflib tells the two headers apart by this one field (the meta data size in the current one).
  const std::uint64_t afterSignature = in.Offset();
  file.legacy = in.Get<std::int32_t>("meta data size") == kLegacyPvfMagic;
  if (file.legacy) {
    file.maxComponents = in.GetU32InRange("component count", 1, kMaxComponents);
    ReadExtent(in, file.header);
    const std::uint32_t slots = in.Get<std::uint32_t>("view slot count");
    ReadSampling(in, file.header);
    ReadViews(in, slots, window, file);
    return file;
  }
  in.SeekTo(afterSignature);
  ReadCommonHeaderAndBody(in, signature, file.header, [&] {
    file.maxComponents = in.GetU32InRange("component count", 1, kMaxComponents);
    const std::uint32_t slots = in.Get<std::uint32_t>("view slot count");
    ReadViews(in, slots, window, file);
  });
  return file;
}

void WritePvf(const std::string& path, const PvfFile& file) {
  BTF_CHECK_EQ(file.views.size(), file.header.views.size());
  io::ByteWriter out;
  if (file.legacy) {
    const char* signature = "!PVF06FC";
    out.PutBytes(std::as_bytes(std::span(signature, std::strlen(signature))));
    out.Put<std::int32_t>(kLegacyPvfMagic);
    out.Put<std::uint32_t>(file.maxComponents);
    out.Put<std::uint32_t>(file.header.width);
    out.Put<std::uint32_t>(file.header.height);
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(file.views.size()));
    PutSampling(out, file.header);
  } else {
    PutCommonHeader(out, "!PVF06FCR", file.header);
    out.Put<std::uint32_t>(file.maxComponents);
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(file.views.size()));
  }
  for (const PvfView& view : file.views) PutView(out, view);
  CommitBytes(path, out);
}

}  // namespace btf::format::bonn
