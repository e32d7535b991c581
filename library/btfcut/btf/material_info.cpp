// Names and sizes of the data-model enumerations (used by headers, btfinfo and error messages).
#include "btfcut/btf/material_info.h"

namespace btf {

std::size_t BytesPerSample(SampleType type) {
  switch (type) {
    case SampleType::kU8:
      return 1;
    case SampleType::kF16:
      return 2;
    case SampleType::kF32:
      return 4;
  }
  return 0;
}

const char* ToString(SampleType type) {
  switch (type) {
    case SampleType::kU8:
      return "u8";
    case SampleType::kF16:
      return "f16";
    case SampleType::kF32:
      return "f32";
  }
  return "?";
}

const char* ToString(Transfer transfer) {
  switch (transfer) {
    case Transfer::kLinear:
      return "linear";
    case Transfer::kGamma:
      return "gamma";
    case Transfer::kSrgb:
      return "srgb";
  }
  return "?";
}

const char* ToString(DynamicRange range) { return range == DynamicRange::kHdr ? "hdr" : "ldr"; }

}  // namespace btf
