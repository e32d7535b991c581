// The coordinate raster file (.btfraster): what the Dump sampler writes and the File rasterizer
// reads, so a scene set up once can be rendered later with other samplers (thesis 6.5.2).
//
// Format, version 1, little-endian, no padding:
//   header:  char magic[8] = "BTFRAST\0"; u32 version = 1; u32 width, height (1..16384);
//            u32 subImageCount (1..4096); per sub-image: string label, u32 passCount (1..65536);
//            u32 crc32 of every header byte after the magic
//   then per sub-image, per pass, one block:
//            string label; f32 radiance[3]; width*height pixel records of
//            { u8 valid; f32 x, y; f32 view[3], light[3], normal[3] } (45 bytes);
//            u32 crc32 of the block's bytes before it
//   string = u32 length (<= 256) + that many bytes. Nothing may follow the last block.
// Reading validates everything before it is used: magic, version, ranges, that the file is exactly
// as long as the header says (before any pixel memory is allocated), each block's CRC, valid flags
// of 0 or 1, finite values, and unit-length directions (|len - 1| <= 1e-3) for valid pixels.
#pragma once

#include "btfcut/io/atomic_file.h"
#include "preview/raster.h"

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace btf::preview {

inline constexpr std::uint32_t kRasterFileVersion = 1;

// Streams passes into a temporary file that appears under its name only on Commit()
// (io::AtomicFile: temp + fsync + rename); destroyed uncommitted, it leaves nothing behind.
class RasterFileWriter {
 public:
  RasterFileWriter(std::string path, int width, int height, std::vector<std::string> subImageLabels,
                   std::vector<int> passCounts);
  // Passes in order: sub-image 0 pass 0, 1, ..., then sub-image 1, ...
  void Append(const LightPass& pass);
  void Commit();

 private:
  std::string path_;
  int width_, height_;
  std::vector<std::string> labels_;
  std::vector<int> passCounts_;
  std::unique_ptr<io::AtomicFile> file_;
  std::size_t appended_ = 0;
  std::size_t expected_ = 0;
};

class RasterFileReader {
 public:
  explicit RasterFileReader(std::string path);
  int Width() const { return width_; }
  int Height() const { return height_; }
  const std::vector<std::string>& SubImageLabels() const { return labels_; }
  int PassCount(int subImage) const { return passCounts_.at(static_cast<std::size_t>(subImage)); }
  LightPass ReadPass(int subImage, int pass);

 private:
  std::string path_;
  std::ifstream in_;
  int width_ = 0, height_ = 0;
  std::vector<std::string> labels_;
  std::vector<int> passCounts_;
  std::vector<std::vector<std::uint64_t>> offsets_;  // block start per sub-image and pass
};

}  // namespace btf::preview
