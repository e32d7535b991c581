// RawBTFReader for the folder layouts: name parsing, completeness checks and per-image decoding
// into the tempBTF sample encoding (8-bit as stored, or linear half/float).
#include "preprocess/raw_btf_reader.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>

namespace btf::preprocess {
namespace {

namespace fs = std::filesystem;

// Splits on one separator character; empty parts are kept so that "a__b" fails to parse.
std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == separator) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

bool AllDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// `token` must be `prefix` followed by 1..4 decimal digits (whole degrees).
std::optional<int> ParseTag(const std::string& token, const char* prefix, std::string* problem) {
  const std::size_t length = std::strlen(prefix);
  const std::string digits = token.substr(std::min(length, token.size()));
  if (token.compare(0, length, prefix) != 0 || !AllDigits(digits) || digits.size() > 4) {
    *problem = fmt::format("'{}' is not '{}' followed by whole degrees", token, prefix);
    return std::nullopt;
  }
  return std::stoi(digits);
}

std::optional<DegreeDirection> MakeDirection(int elevation, int azimuth, const char* what, std::string* problem) {
  if (elevation > 90) {
    *problem = fmt::format("{} elevation {} is outside [0, 90] degrees", what, elevation);
    return std::nullopt;
  }
  if (azimuth >= 360) {
    *problem = fmt::format("{} azimuth {} is outside [0, 360) degrees", what, azimuth);
    return std::nullopt;
  }
  return DegreeDirection{elevation, azimuth};
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Image extensions of each layout; anything else inside a view folder is an error, so that a
// stray file never silently drops out of the set.
std::vector<std::string> Extensions(Layout layout) {
  switch (layout) {
    case Layout::kUbo2003:
      return {".jpg", ".jpeg"};
    case Layout::kUtia:
      return {".png", ".exr"};
    case Layout::kAtriumHdr:
      return {".hdr"};
  }
  return {};
}

const char* ExampleName(Layout layout) {
  switch (layout) {
    case Layout::kUbo2003:
      return "00008 tl000 pl000 tv030 pv030.jpg";
    case Layout::kUtia:
      return "tl000_pl000_tv030_pv030.png";
    case Layout::kAtriumHdr:
      return "00008 tl000 pl000 tv030 pv030.hdr";
  }
  return "";
}

std::string Spell(const DegreeDirection& d, const char* kind) {
  return fmt::format("t{}{:03} p{}{:03}", kind, d.elevation, kind, d.azimuth);
}

bool IsHidden(const fs::path& path) { return path.filename().string().starts_with('.'); }

float Linearize(float code, Transfer transfer, float gamma) {
  switch (transfer) {
    case Transfer::kLinear:
      return code;
    case Transfer::kGamma:
      return std::pow(code, gamma);
    case Transfer::kSrgb:
      return code <= 0.04045f ? code / 12.92f : std::pow((code + 0.055f) / 1.055f, 2.4f);
  }
  return code;
}

// CIE XYZ -> linear Rec.709 RGB, D65 white (IEC 61966-2-1).
constexpr float kXyzToRgb[3][3] = {{3.2404542f, -1.5371385f, -0.4985314f},
                                   {-0.9692660f, 1.8760108f, 0.0415560f},
                                   {0.0556434f, -0.2040259f, 1.0572252f}};

bool IsFloat(image::PixelType type) { return type == image::PixelType::kF16 || type == image::PixelType::kF32; }

const char* Describe(image::PixelType type) {
  switch (type) {
    case image::PixelType::kU8:
      return "8-bit";
    case image::PixelType::kU16:
      return "16-bit integer";
    case image::PixelType::kF16:
      return "half float";
    case image::PixelType::kF32:
      return "float";
  }
  return "unknown";
}

// Float images can hold NaN or infinity (broken sensor pixels, failed merges), and a value above
// 65504 becomes infinity in half precision: neither may reach the tempBTF. Names the first bad
// sample; `source` re-reads the image in float to say which of the two it was.
void CheckFinite(const std::string& path, const ImageGeometry& g, SampleType type, std::span<const std::byte> stored,
                 const std::function<std::vector<float>()>& source) {
  const std::size_t samples = stored.size() / g.bytesPerSample;
  std::size_t bad = samples;
  if (type == SampleType::kF32) {
    const auto* f = reinterpret_cast<const float*>(stored.data());
    for (std::size_t i = 0; i < samples && bad == samples; ++i)
      if (!std::isfinite(f[i])) bad = i;
  } else if (type == SampleType::kF16) {
    const auto* h = reinterpret_cast<const Imath::half*>(stored.data());
    for (std::size_t i = 0; i < samples && bad == samples; ++i)
      if (!h[i].isFinite()) bad = i;
  }
  if (bad == samples) return;
  const std::size_t pixel = bad / g.channels;
  const std::string where =
      fmt::format("sample at x {}, y {}, channel {}", pixel % g.width, pixel / g.width, bad % g.channels);
  const float value = source()[bad];
  if (std::isfinite(value)) {
    throw DataError(path, "pixels",
                    fmt::format("{} is {}, above the largest half float (65504); store the set as f32 "
                                "(<Output sampleType=\"f32\"/>) or scale it down",
                                where, value));
  }
  throw DataError(path, "pixels", fmt::format("{} is {} (NaN or infinity in the image)", where, value));
}

}  // namespace

const char* ToString(Layout layout) {
  switch (layout) {
    case Layout::kUbo2003:
      return "ubo2003";
    case Layout::kUtia:
      return "utia";
    case Layout::kAtriumHdr:
      return "atrium-hdr";
  }
  return "unknown";
}

SphericalDirection DegreeDirection::Radians() const {
  constexpr double kPerDegree = std::numbers::pi / 180.0;
  return SphericalDirection{elevation * kPerDegree, azimuth * kPerDegree};
}

std::optional<ParsedName> ParseImageName(Layout layout, const std::string& fileName, std::string* problem) {
  const fs::path path(fileName);
  const std::string extension = Lower(path.extension().string());
  const auto allowed = Extensions(layout);
  const std::string expected = fmt::format("expected a name like '{}'", ExampleName(layout));
  if (std::find(allowed.begin(), allowed.end(), extension) == allowed.end()) {
    *problem =
        fmt::format("extension '{}' is not an image of the {} layout; {}", extension, ToString(layout), expected);
    return std::nullopt;
  }
  const bool spaced = layout != Layout::kUtia;
  std::vector<std::string> tokens = Split(path.stem().string(), spaced ? ' ' : '_');
  // UBO2003 and ATRIUM lead with a running number that carries no direction.
  if (spaced) {
    if (tokens.size() != 5 || !AllDigits(tokens[0])) {
      *problem = expected;
      return std::nullopt;
    }
    tokens.erase(tokens.begin());
  } else if (tokens.size() != 4) {
    *problem = expected;
    return std::nullopt;
  }
  std::string detail;
  const auto tl = ParseTag(tokens[0], "tl", &detail);
  const auto pl = tl ? ParseTag(tokens[1], "pl", &detail) : std::nullopt;
  const auto tv = pl ? ParseTag(tokens[2], "tv", &detail) : std::nullopt;
  const auto pv = tv ? ParseTag(tokens[3], "pv", &detail) : std::nullopt;
  if (!pv) {
    *problem = detail + "; " + expected;
    return std::nullopt;
  }
  const auto light = MakeDirection(*tl, *pl, "light", problem);
  const auto view = light ? MakeDirection(*tv, *pv, "view", problem) : std::nullopt;
  if (!view) return std::nullopt;
  return ParsedName{*view, *light};
}

std::optional<DegreeDirection> ParseViewFolderName(const std::string& folderName, std::string* problem) {
  const std::vector<std::string> tokens = Split(folderName, '_');
  std::string detail = "expected a view folder named like 'tv030_pv030'";
  if (tokens.size() != 2) {
    *problem = detail;
    return std::nullopt;
  }
  const auto tv = ParseTag(tokens[0], "tv", &detail);
  const auto pv = tv ? ParseTag(tokens[1], "pv", &detail) : std::nullopt;
  if (!pv) {
    *problem = detail;
    return std::nullopt;
  }
  return MakeDirection(*tv, *pv, "view", problem);
}

FolderBtfReader::FolderBtfReader(FolderReaderOptions options) : options_(std::move(options)) {
  Scan();
  Probe();
}

void FolderBtfReader::Scan() {
  const fs::path root(options_.directory);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw IoError(options_.directory, "not a folder (the input data set)");

  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(root)) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());  // directory order differs between file systems

  std::map<DegreeDirection, fs::path> viewFolders;
  for (const fs::path& entry : entries) {
    if (IsHidden(entry)) continue;
    if (!fs::is_directory(entry)) {
      log::Debug("ignoring {} (not a view folder)", entry.string());
      continue;
    }
    std::string problem;
    const auto view = ParseViewFolderName(entry.filename().string(), &problem);
    if (!view) throw DataError(entry.string(), "name", problem);
    const auto [it, inserted] = viewFolders.emplace(*view, entry);
    if (!inserted) {
      throw DataError(entry.string(), "name", fmt::format("names the same view as {}", it->second.string()));
    }
  }
  if (viewFolders.empty()) {
    throw DataError(options_.directory, "", "no view folders (named like 'tv030_pv030') found");
  }

  // Per view, light -> file. Parsed fully first, so completeness is judged on the whole set.
  std::map<DegreeDirection, std::map<DegreeDirection, fs::path>> images;
  std::map<DegreeDirection, fs::path> lightExample;  // a file with that light, for messages
  for (const auto& [view, folder] : viewFolders) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    auto& lights = images[view];
    for (const fs::path& file : files) {
      if (IsHidden(file)) continue;
      if (fs::is_directory(file)) throw DataError(file.string(), "", "unexpected folder inside a view folder");
      std::string problem;
      const auto name = ParseImageName(options_.layout, file.filename().string(), &problem);
      if (!name) throw DataError(file.string(), "name", problem);
      if (name->view != view) {
        throw DataError(file.string(), "view",
                        fmt::format("the name says view {} but the file lies in the folder of view {}",
                                    Spell(name->view, "v"), Spell(view, "v")));
      }
      const auto [it, inserted] = lights.emplace(name->light, file);
      if (!inserted) {
        throw DataError(file.string(), "",
                        fmt::format("duplicate image: {} already holds view {} light {}", it->second.string(),
                                    Spell(view, "v"), Spell(name->light, "l")));
      }
      lightExample.emplace(name->light, file);
    }
    if (lights.empty()) throw DataError(folder.string(), "", "view folder holds no images");
  }

  for (const auto& [light, example] : lightExample) lights_.push_back(light);
  for (const auto& [view, lights] : images) {
    if (lights.size() != lights_.size()) {
      for (const auto& [light, example] : lightExample) {
        if (!lights.contains(light)) {
          throw DataError(viewFolders.at(view).string(), "",
                          fmt::format("missing image: no file for light {} in this view, which "
                                      "other views have (e.g. {})",
                                      Spell(light, "l"), example.string()));
        }
      }
    }
    views_.push_back(view);
    for (const auto& [light, file] : lights) files_.push_back(file.string());
  }
  log::Info("{}: {} views x {} lights = {} images ({} layout)", options_.directory, views_.size(), lights_.size(),
            files_.size(), ToString(options_.layout));
}

void FolderBtfReader::Probe() {
  const std::string& first = files_.front();
  firstSpec_ = image::ReadSpec(first);
  if (firstSpec_.width <= 0 || firstSpec_.height <= 0) throw DataError(first, "size", "image is empty");
  // Float images may carry any number of bands (multispectral EXR); 8-bit camera images are grey or RGB.
  const bool floatFile = IsFloat(firstSpec_.storedType);
  if (!floatFile && firstSpec_.channels != 1 && firstSpec_.channels != 3) {
    throw DataError(first, "channels",
                    fmt::format("8-bit image has {} channels; expected 1 (grey) or 3 (RGB)", firstSpec_.channels));
  }
  if (firstSpec_.storedType == image::PixelType::kU16) {
    throw DataError(first, "type", "16-bit integer images are not supported (8-bit or float only)");
  }
  floatImages_ = IsFloat(firstSpec_.storedType);
  const bool xyz = options_.colorSpace == SourceColorSpace::kXyz;
  if (xyz && firstSpec_.channels != 3) {
    throw DataError(first, "channels", "XYZ conversion needs 3-channel images");
  }

  // 8-bit samples stay as they are only where nothing has to be converted.
  SampleType type = SampleType::kF16;
  switch (options_.outputType) {
    case OutputType::kAuto:
      type = (floatImages_ || xyz) ? SampleType::kF16 : SampleType::kU8;
      break;
    case OutputType::kU8:
      type = SampleType::kU8;
      break;
    case OutputType::kF16:
      type = SampleType::kF16;
      break;
    case OutputType::kF32:
      type = SampleType::kF32;
      break;
  }
  if (type == SampleType::kU8 && floatImages_) {
    throw DataError(first, "type", "float images cannot be stored as 8-bit samples; use sampleType f16 or f32");
  }
  if (type == SampleType::kU8 && xyz) {
    throw DataError(first, "type", "XYZ images are converted to RGB, which needs sampleType f16 or f32");
  }
  encoding_ = SampleEncoding{};
  encoding_.type = type;
  if (type == SampleType::kU8) {
    encoding_.transfer = options_.transfer;
    encoding_.gamma = options_.gamma;
  }
  if (type != SampleType::kU8 && !floatImages_) {
    linearOfCode_.resize(256);
    for (int code = 0; code < 256; ++code) {
      linearOfCode_[code] = Linearize(static_cast<float>(code) / 255.0f, options_.transfer, options_.gamma);
    }
  }

  geometry_.width = static_cast<std::uint32_t>(firstSpec_.width);
  geometry_.height = static_cast<std::uint32_t>(firstSpec_.height);
  geometry_.channels = static_cast<std::uint32_t>(firstSpec_.channels);
  geometry_.bytesPerSample = BytesPerSample(type);
  geometry_.imageCount = files_.size();

  material_.name = options_.materialName.empty()
                       ? fs::weakly_canonical(fs::absolute(options_.directory)).filename().string()
                       : options_.materialName;
  material_.source = fmt::format("{} {}", ToString(options_.layout), options_.directory);
  material_.width = geometry_.width;
  material_.height = geometry_.height;
  if (geometry_.channels == 3 || geometry_.channels == 1) {
    material_.channelNames =
        geometry_.channels == 3 ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Y"};
    material_.colorSpace = geometry_.channels == 3 ? "linear-rec709" : "linear-grey";
  } else {
    // Multispectral: keep the file's band names, they are all that says what a band means.
    material_.channelNames = firstSpec_.channelNames;
    material_.channelNames.resize(geometry_.channels);
    for (std::uint32_t c = 0; c < geometry_.channels; ++c) {
      if (material_.channelNames[c].empty()) material_.channelNames[c] = fmt::format("band{}", c);
    }
    material_.colorSpace = "spectral";
  }
  material_.dynamicRange = floatImages_ ? DynamicRange::kHdr : DynamicRange::kLdr;
  log::Info("images {}x{}, {} channels, {} ({}); stored as {}{}", geometry_.width, geometry_.height, geometry_.channels,
            Describe(firstSpec_.storedType), firstSpec_.format, ToString(type),
            type == SampleType::kU8 ? fmt::format(" with transfer {}", ToString(encoding_.transfer)) : "");
}

std::uint64_t FolderBtfReader::DecodeScratchBytes() const {
  if (encoding_.type == SampleType::kU8) return 0;
  if (floatImages_ && options_.colorSpace == SourceColorSpace::kRgb) return 0;
  // Per sample: the linear float, plus the 8-bit code it came from.
  const std::uint64_t samples = std::uint64_t{geometry_.width} * geometry_.height * geometry_.channels;
  return samples * (floatImages_ ? sizeof(float) : sizeof(float) + 1);
}

void FolderBtfReader::Decode(std::uint64_t index, std::span<std::byte> out) const {
  const std::string& path = files_.at(index);
  BTF_CHECK_EQ(out.size(), geometry_.ImageBytes());
  const auto checkClass = [&](const image::ImageSpec& spec) {
    if (spec.storedType != firstSpec_.storedType && !(IsFloat(spec.storedType) && floatImages_)) {
      throw DataError(path, "type",
                      fmt::format("image holds {} samples, the first image ({}) {}", Describe(spec.storedType),
                                  files_.front(), Describe(firstSpec_.storedType)));
    }
  };
  const std::size_t samples = out.size() / geometry_.bytesPerSample;
  const bool xyz = options_.colorSpace == SourceColorSpace::kXyz;

  if (encoding_.type == SampleType::kU8) {
    checkClass(image::ReadPixelsStrict(path, firstSpec_, image::PixelType::kU8, out));
    return;
  }
  const auto asFloats = [&] {
    std::vector<float> values(samples);
    image::ReadPixelsStrict(path, firstSpec_, image::PixelType::kF32, std::as_writable_bytes(std::span(values)));
    return values;
  };
  if (floatImages_ && !xyz) {
    // Straight into the output: OpenImageIO converts to half itself.
    const auto type = encoding_.type == SampleType::kF16 ? image::PixelType::kF16 : image::PixelType::kF32;
    checkClass(image::ReadPixelsStrict(path, firstSpec_, type, out));
    CheckFinite(path, geometry_, encoding_.type, out, asFloats);
    return;
  }

  // Conversions: decode to linear floats, then store. The scratch lives per decode thread.
  thread_local std::vector<float> linear;
  thread_local std::vector<std::uint8_t> codes;
  linear.resize(samples);
  if (floatImages_) {
    checkClass(
        image::ReadPixelsStrict(path, firstSpec_, image::PixelType::kF32, std::as_writable_bytes(std::span(linear))));
  } else {
    codes.resize(samples);
    checkClass(
        image::ReadPixelsStrict(path, firstSpec_, image::PixelType::kU8, std::as_writable_bytes(std::span(codes))));
    for (std::size_t i = 0; i < samples; ++i) linear[i] = linearOfCode_[codes[i]];
  }
  if (xyz) {
    for (std::size_t i = 0; i + 2 < samples; i += 3) {
      const float x = linear[i], y = linear[i + 1], z = linear[i + 2];
      for (int row = 0; row < 3; ++row) {
        linear[i + row] = kXyzToRgb[row][0] * x + kXyzToRgb[row][1] * y + kXyzToRgb[row][2] * z;
      }
    }
  }
  if (encoding_.type == SampleType::kF32) {
    std::memcpy(out.data(), linear.data(), samples * sizeof(float));
  } else {
    auto* half = reinterpret_cast<Imath::half*>(out.data());
    for (std::size_t i = 0; i < samples; ++i) half[i] = Imath::half(linear[i]);
  }
  if (floatImages_) CheckFinite(path, geometry_, encoding_.type, out, [&] { return linear; });
}

}  // namespace btf::preprocess
