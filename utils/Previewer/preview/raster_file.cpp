// Coordinate raster files: writer and validating reader (format in raster_file.h). The reader is
// written for untrusted input: every size is checked against the file before it is trusted.
#include "preview/raster_file.h"

#include "btfcut/errors.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"

#include <cmath>
#include <cstring>
#include <filesystem>

namespace btf::preview {
namespace {

constexpr char kMagic[8] = {'B', 'T', 'F', 'R', 'A', 'S', 'T', '\0'};
constexpr std::uint32_t kMaxSize = 16384, kMaxSubImages = 4096, kMaxPasses = 65536, kMaxLabel = 256;
constexpr std::uint64_t kPixelBytes = 1 + 11 * 4;

void PutVec(io::ByteWriter& w, const glm::vec3& v) {
  w.Put(v.x);
  w.Put(v.y);
  w.Put(v.z);
}

std::string Clip(const std::string& label) { return label.size() > kMaxLabel ? label.substr(0, kMaxLabel) : label; }

}  // namespace

RasterFileWriter::RasterFileWriter(std::string path, int width, int height, std::vector<std::string> subImageLabels,
                                   std::vector<int> passCounts)
    : path_(std::move(path)),
      width_(width),
      height_(height),
      labels_(std::move(subImageLabels)),
      passCounts_(std::move(passCounts)) {
  if (width_ < 1 || height_ < 1 || width_ > static_cast<int>(kMaxSize) || height_ > static_cast<int>(kMaxSize) ||
      labels_.empty() || labels_.size() > kMaxSubImages || labels_.size() != passCounts_.size())
    throw Error(
        fmt::format("{}: cannot store a {}x{} raster with {} sub-images", path_, width_, height_, labels_.size()));
  io::ByteWriter header;
  header.Put(kRasterFileVersion);
  header.Put(static_cast<std::uint32_t>(width_));
  header.Put(static_cast<std::uint32_t>(height_));
  header.Put(static_cast<std::uint32_t>(labels_.size()));
  for (std::size_t s = 0; s < labels_.size(); ++s) {
    if (passCounts_[s] < 1 || passCounts_[s] > static_cast<int>(kMaxPasses))
      throw Error(fmt::format("{}: sub-image {} has {} passes (1..{})", path_, s, passCounts_[s], kMaxPasses));
    header.PutString(Clip(labels_[s]));
    header.Put(static_cast<std::uint32_t>(passCounts_[s]));
    expected_ += static_cast<std::size_t>(passCounts_[s]);
  }
  file_ = std::make_unique<io::AtomicFile>(path_);
  file_->Write(kMagic, sizeof kMagic);
  file_->Write(header.Bytes());
  const std::uint32_t crc = io::Crc32(header.Bytes());
  file_->Write(&crc, sizeof crc);
}

void RasterFileWriter::Append(const LightPass& pass) {
  if (appended_ == expected_) throw InternalError(fmt::format("{}: more passes than the header announced", path_));
  if (pass.raster.width != width_ || pass.raster.height != height_)
    throw InternalError(fmt::format("{}: a {}x{} pass in a {}x{} raster file", path_, pass.raster.width,
                                    pass.raster.height, width_, height_));
  io::ByteWriter block;
  block.PutString(Clip(pass.label));
  for (float r : pass.radiance) block.Put(r);
  for (std::size_t i = 0; i < pass.raster.PixelCount(); ++i) {
    const BtfCoordinate& c = pass.raster.coords[i];
    block.Put(static_cast<std::uint8_t>(pass.raster.valid[i] ? 1 : 0));
    block.Put(c.x);
    block.Put(c.y);
    PutVec(block, c.view);
    PutVec(block, c.light);
    PutVec(block, c.normal);
  }
  const std::uint32_t crc = io::Crc32(block.Bytes());
  file_->Write(block.Bytes());
  file_->Write(&crc, sizeof crc);
  ++appended_;
}

void RasterFileWriter::Commit() {
  if (appended_ != expected_)
    throw InternalError(fmt::format("{}: {} of {} passes written", path_, appended_, expected_));
  file_->Commit();
}

RasterFileReader::RasterFileReader(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const std::uint64_t fileSize = std::filesystem::file_size(path_, ec);
  if (ec) throw IoError(path_, "cannot read the raster file: " + ec.message());
  in_.open(path_, std::ios::binary);
  if (!in_) throw IoError(path_, "cannot open the raster file");
  // The header is small by construction (bounded labels and counts): read at most what it can be.
  const std::uint64_t maxHeader = 8 + 16 + kMaxSubImages * (8 + kMaxLabel) + 4;
  std::vector<std::byte> head(static_cast<std::size_t>(std::min(fileSize, maxHeader)));
  in_.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  if (head.size() < 8 || std::memcmp(head.data(), kMagic, 8) != 0)
    throw DataError(path_, "magic", "not a btfcut coordinate raster file");
  io::ByteReader r(std::span<const std::byte>(head).subspan(8), path_);
  const std::uint32_t version = r.Get<std::uint32_t>("version");
  if (version != kRasterFileVersion)
    throw DataError(path_, "version",
                    fmt::format("version {} is not supported (this build reads {})", version, kRasterFileVersion));
  width_ = static_cast<int>(r.GetU32InRange("width", 1, kMaxSize));
  height_ = static_cast<int>(r.GetU32InRange("height", 1, kMaxSize));
  const std::uint32_t subImages = r.GetU32InRange("subImageCount", 1, kMaxSubImages);
  for (std::uint32_t s = 0; s < subImages; ++s) {
    labels_.push_back(r.GetString("subImageLabel", kMaxLabel));
    passCounts_.push_back(static_cast<int>(r.GetU32InRange("passCount", 1, kMaxPasses)));
  }
  const std::size_t headerBytes = head.size() - 8 - r.Remaining();
  const std::uint32_t crc = r.Get<std::uint32_t>("headerCrc");
  if (io::ChecksumMismatch(io::Crc32(std::span<const std::byte>(head).subspan(8, headerBytes)), crc))
    throw DataError(path_, "headerCrc", "the header checksum does not match (corrupt file)");
  // Walk the blocks by their label lengths so that the total size is known before any pixel data
  // is read: a truncated or padded file fails here, not halfway through a render.
  std::uint64_t offset = 8 + headerBytes + 4;
  const std::uint64_t pixelBytes = static_cast<std::uint64_t>(width_) * height_ * kPixelBytes;
  offsets_.resize(subImages);
  for (std::uint32_t s = 0; s < subImages; ++s) {
    for (int p = 0; p < passCounts_[s]; ++p) {
      std::uint32_t labelLength = 0;
      if (offset + 4 > fileSize)
        throw DataError(path_, "pass", fmt::format("the file ends before pass {} of sub-image {}", p, s));
      in_.seekg(static_cast<std::streamoff>(offset));
      in_.read(reinterpret_cast<char*>(&labelLength), 4);
      if (!in_ || labelLength > kMaxLabel) throw DataError(path_, "passLabel", "bad label length");
      offsets_[s].push_back(offset);
      offset += 4 + labelLength + 12 + pixelBytes + 4;
      if (offset > fileSize)
        throw DataError(path_, "pass", fmt::format("the file ends inside pass {} of sub-image {}", p, s));
    }
  }
  if (offset != fileSize)
    throw DataError(path_, "", fmt::format("{} bytes follow the last pass (corrupt file)", fileSize - offset));
}

LightPass RasterFileReader::ReadPass(int subImage, int pass) {
  if (subImage < 0 || subImage >= static_cast<int>(offsets_.size()) || pass < 0 || pass >= PassCount(subImage))
    throw InternalError(fmt::format("{}: no pass {} of sub-image {}", path_, pass, subImage));
  const std::uint64_t start = offsets_[subImage][pass];
  const std::uint64_t end = pass + 1 < PassCount(subImage)                     ? offsets_[subImage][pass + 1]
                            : subImage + 1 < static_cast<int>(offsets_.size()) ? offsets_[subImage + 1][0]
                                                                               : std::filesystem::file_size(path_);
  std::vector<std::byte> block(end - start);
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(start));
  in_.read(reinterpret_cast<char*>(block.data()), static_cast<std::streamsize>(block.size()));
  if (!in_) throw IoError(path_, "cannot read a pass");
  std::uint32_t crc;
  std::memcpy(&crc, block.data() + block.size() - 4, 4);
  if (io::ChecksumMismatch(io::Crc32(std::span<const std::byte>(block).first(block.size() - 4)), crc))
    throw DataError(path_, "passCrc",
                    fmt::format("pass {} of sub-image {}: checksum mismatch (corrupt file)", pass, subImage));
  io::ByteReader r(std::span<const std::byte>(block).first(block.size() - 4), path_);
  LightPass out;
  out.label = r.GetString("passLabel", kMaxLabel);
  for (float& v : out.radiance) v = r.Get<float>("radiance");
  out.raster.Resize(width_, height_);
  const auto vec = [&](const char* field) {
    glm::vec3 v;
    v.x = r.Get<float>(field);
    v.y = r.Get<float>(field);
    v.z = r.Get<float>(field);
    return v;
  };
  for (std::size_t i = 0; i < out.raster.PixelCount(); ++i) {
    const std::uint8_t valid = r.Get<std::uint8_t>("valid");
    if (valid > 1) throw DataError(path_, "valid", fmt::format("pixel {}: flag {} is neither 0 nor 1", i, valid));
    BtfCoordinate& c = out.raster.coords[i];
    c.x = r.Get<float>("x");
    c.y = r.Get<float>("y");
    c.view = vec("view");
    c.light = vec("light");
    c.normal = vec("normal");
    out.raster.valid[i] = valid;
    if (valid) {
      for (const glm::vec3* v : {&c.view, &c.light}) {
        const float len = std::sqrt(v->x * v->x + v->y * v->y + v->z * v->z);
        if (std::abs(len - 1.0f) > 1e-3f)
          throw DataError(path_, v == &c.view ? "view" : "light",
                          fmt::format("pixel {}: not a unit vector (length {})", i, len));
      }
    }
  }
  r.ExpectEnd();
  return out;
}

}  // namespace btf::preview
