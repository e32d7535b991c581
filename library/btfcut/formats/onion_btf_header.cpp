// Validation of an onionBTF header: the discretization's angles and the sizes. Apart from the
// onionBTF reader and writer because the codeBTF reader (and so every decoder) checks its
// discretization with it too.
#include "btfcut/formats/onion_btf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/material_codec.h"

#include <numbers>

namespace btf::format {
namespace {

constexpr std::uint64_t kMaxTexelValues = 1ull << 28;

void ValidateAngles(const std::string& path, const char* field, const std::vector<double>& values, double lo,
                    double hi) {
  if (values.empty() || values.size() > kMaxDiscretizationSteps) {
    throw DataError(path, field, fmt::format("{} steps, expected 1..{}", values.size(), kMaxDiscretizationSteps));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= lo && values[i] <= hi)) {
      throw DataError(path, field, fmt::format("step {} = {} rad is outside [{}, {}]", i, values[i], lo, hi));
    }
    if (i > 0 && !(values[i] > values[i - 1])) {
      throw DataError(path, field,
                      fmt::format("steps must increase, but step {} = {} follows {}", i, values[i], values[i - 1]));
    }
  }
}

}  // namespace

void ValidateOnionBtfHeader(const std::string& path, const OnionBtfHeader& header) {
  constexpr double kPi = std::numbers::pi;
  ValidateMaterial(path, header.material);
  ValidateEncoding(path, header.encoding);
  if (header.encoding.type == SampleType::kU8) {
    throw DataError(path, "sample type", "onionBTF stores f16 or f32 values, not 8-bit codes");
  }
  const OnionDiscretization& d = header.discretization;
  ValidateAngles(path, "view azimuths", d.viewAzimuths, 0.0, 2.0 * kPi);
  ValidateAngles(path, "view elevations", d.viewElevations, 0.0, kPi / 2);
  ValidateAngles(path, "alphas", d.alphas, -kPi / 2, kPi / 2);
  ValidateAngles(path, "betas", d.betas, -kPi / 2, kPi / 2);
  if (header.ValuesPerTexel() > kMaxTexelValues) {
    throw DataError(path, "values per texel",
                    fmt::format("{} exceed the limit of {}", header.ValuesPerTexel(), kMaxTexelValues));
  }
  if (header.texelsPerBlock == 0) throw DataError(path, "texels per block", "must be positive");
}

}  // namespace btf::format
