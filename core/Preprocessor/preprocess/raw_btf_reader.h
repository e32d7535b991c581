// RawBTFReader (spec 6.2.1): finds the images of a measured BTF in one of the public folder
// layouts (UBO2003, UTIA, ATRIUM HDR), parses their directions and decodes them one at a time.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/image/image_file.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace btf::preprocess {

// The folder layouts we read. All hold one folder per view named `tvEEE_pvAAA`.
//   kUbo2003:   files `NNNNN tlEEE plAAA tvEEE pvAAA.jpg` (running number, then light and view)
//   kUtia:      files `tlEEE_plAAA_tvEEE_pvAAA.png` or `.exr`
//   kAtriumHdr: UBO2003 names with Radiance `.hdr` images
enum class Layout { kUbo2003, kUtia, kAtriumHdr };
const char* ToString(Layout layout);

// A measured direction as the data sets spell it: whole degrees. Kept exact (integers) so that
// "same light in every view" and "duplicate" are decided without floating-point tolerance.
struct DegreeDirection {
  int elevation = 0;                                         // [0, 90] from the normal
  int azimuth = 0;                                           // [0, 360) from +x towards +y
  auto operator<=>(const DegreeDirection&) const = default;  // elevation first, then azimuth
  SphericalDirection Radians() const;
};

// The directions a file name states.
struct ParsedName {
  DegreeDirection view;
  DegreeDirection light;
};
// Parse a file name (with extension) / a view folder name; std::nullopt with `problem` set when
// the name does not follow the layout. Exposed for the tests.
std::optional<ParsedName> ParseImageName(Layout layout, const std::string& fileName, std::string* problem);
std::optional<DegreeDirection> ParseViewFolderName(const std::string& folderName, std::string* problem);

// What the Reshaper needs to know about the images: all share it (checked while decoding).
struct ImageGeometry {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t channels = 0;
  std::size_t bytesPerSample = 1;  // of the stored (output) encoding
  std::uint64_t imageCount = 0;    // views * lights, image index = view * lights + light

  std::uint64_t PixelBytes() const { return std::uint64_t{channels} * bytesPerSample; }
  std::uint64_t RowBytes() const { return PixelBytes() * width; }
  std::uint64_t ImageBytes() const { return RowBytes() * height; }
  std::uint64_t TexelRecordBytes() const { return PixelBytes() * imageCount; }
  std::uint64_t TotalBytes() const { return ImageBytes() * imageCount; }
};

// The interface the Reshaper consumes: a fixed set of equally shaped images, each decoded on
// demand into the tempBTF sample encoding. Decode() must be safe to call from several threads.
class RawBtfReader {
 public:
  virtual ~RawBtfReader() = default;
  virtual const ImageGeometry& Geometry() const = 0;
  // The file behind image `index` (for messages).
  virtual const std::string& ImagePath(std::uint64_t index) const = 0;
  // Writes image `index` into `out` (Geometry().ImageBytes() bytes): interleaved, row-major, top
  // row first, samples in the output encoding. Throws DataError naming the file.
  virtual void Decode(std::uint64_t index, std::span<std::byte> out) const = 0;
  // Memory each decoding thread holds besides `out` (conversion buffers), for the budget.
  virtual std::uint64_t DecodeScratchBytes() const = 0;
};

// How 8-bit images were encoded and how to store the samples.
enum class OutputType { kAuto, kU8, kF16, kF32 };  // kAuto: u8 for 8-bit images, f16 for float
enum class SourceColorSpace { kRgb, kXyz };        // kXyz: convert to linear Rec.709 (D65)

struct FolderReaderOptions {
  Layout layout = Layout::kUbo2003;
  std::string directory;
  std::string materialName;  // empty: the folder's name
  // Transfer function of 8-bit (integer) images; float images are always linear.
  Transfer transfer = Transfer::kGamma;
  float gamma = 2.2f;
  SourceColorSpace colorSpace = SourceColorSpace::kRgb;
  OutputType outputType = OutputType::kAuto;
};

// The reference RawBTFReader for the folder layouts. The constructor scans the folders, parses
// every name, checks the set is complete and reads the first image's header; it decodes nothing.
class FolderBtfReader final : public RawBtfReader {
 public:
  explicit FolderBtfReader(FolderReaderOptions options);

  const ImageGeometry& Geometry() const override { return geometry_; }
  const std::string& ImagePath(std::uint64_t index) const override { return files_[index]; }
  void Decode(std::uint64_t index, std::span<std::byte> out) const override;
  std::uint64_t DecodeScratchBytes() const override;

  // Sorted by elevation, then azimuth; images are indexed view * Lights().size() + light.
  const std::vector<DegreeDirection>& Views() const { return views_; }
  const std::vector<DegreeDirection>& Lights() const { return lights_; }
  // Material description, encoding and directions for the tempBTF header.
  const MaterialInfo& Material() const { return material_; }
  const SampleEncoding& Encoding() const { return encoding_; }

 private:
  void Scan();
  void Probe();

  FolderReaderOptions options_;
  std::vector<DegreeDirection> views_;
  std::vector<DegreeDirection> lights_;
  std::vector<std::string> files_;
  ImageGeometry geometry_;
  MaterialInfo material_;
  SampleEncoding encoding_;
  image::ImageSpec firstSpec_;       // every image must match its size and channel count
  bool floatImages_ = false;         // the images hold float samples (EXR, HDR), else integers
  std::vector<float> linearOfCode_;  // 8-bit code -> linear value, when 8-bit images become floats
};

}  // namespace btf::preprocess
