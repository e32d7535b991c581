// The window memory (6.3.2, 6.3.4.2): the current texel and its spatial neighbourhood, one data
// plane per colour space, with the Gaussian weights the SSIM compare units use.
#pragma once

#include "btfcut/formats/onion_btf.h"

#include <cstdint>
#include <list>
#include <memory>
#include <unordered_map>
#include <vector>

namespace btf::compress {

struct Window {
  std::uint64_t samples = 0;     // angular samples per texel (nThetaV nPhiV nAlpha nBeta)
  std::uint32_t texels = 0;      // window texels inside the material (clipped at borders)
  std::uint32_t centre = 0;      // index of the compressed texel among them
  std::uint64_t generation = 0;  // changes with every new texel (lazy transforms)
  std::vector<float> weights;    // per window texel, sum 1
  struct Plane {
    std::uint32_t channels = 0;
    std::vector<float> data;           // [texel][sample][channel]
    std::uint64_t generation = ~0ull;  // the window generation the data belong to
  };
  std::vector<Plane> planes;  // 0: the input data; Transform nodes own the others

  float* At(std::uint32_t plane, std::uint32_t texel, std::uint64_t sample) {
    Plane& p = planes[plane];
    return p.data.data() + (std::uint64_t{texel} * samples + sample) * p.channels;
  }
  const float* At(std::uint32_t plane, std::uint32_t texel, std::uint64_t sample) const {
    const Plane& p = planes[plane];
    return p.data.data() + (std::uint64_t{texel} * samples + sample) * p.channels;
  }
};

// Gaussian weights of a size x size window (sigma in texels) centred at (x, y), clipped to the
// width x height material and normalised; `texels` receives the texel indices in row order.
std::vector<float> WindowWeights(std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t size, double sigma, std::vector<std::uint64_t>& texels,
                                 std::uint32_t& centre);

// Assembles windows from the onionBTF, keeping recently read texels (LRU, `cacheBytes`), so that
// sequential order reads each texel about once.
class WindowManager {
 public:
  WindowManager(format::OnionBtfReader& reader, std::uint32_t size, double sigma, std::uint64_t cacheBytes);
  // Fills plane 0 of `window` (other planes are sized by the caller) for texel index `texel`.
  void Load(std::uint64_t texel, Window& window);
  std::uint64_t TexelsRead() const { return texelsRead_; }

 private:
  const std::vector<float>& Texel(std::uint64_t index);
  format::OnionBtfReader& reader_;
  std::uint32_t size_;
  double sigma_;
  std::uint64_t capacity_;  // texels
  std::list<std::uint64_t> lru_;
  std::unordered_map<std::uint64_t, std::pair<std::vector<float>, std::list<std::uint64_t>::iterator>> cache_;
  std::uint64_t texelsRead_ = 0;
  std::uint64_t generation_ = 0;
};

}  // namespace btf::compress
