// Window assembly: Gaussian weights clipped at the material border and an LRU texel cache over
// the onionBTF reader.
#include "compress/window.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <cmath>

namespace btf::compress {

std::vector<float> WindowWeights(std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t size, double sigma, std::vector<std::uint64_t>& texels,
                                 std::uint32_t& centre) {
  const int radius = static_cast<int>(size / 2);
  std::vector<double> raw;
  texels.clear();
  double sum = 0;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const long long tx = static_cast<long long>(x) + dx, ty = static_cast<long long>(y) + dy;
      if (tx < 0 || ty < 0 || tx >= width || ty >= height) continue;  // clipped, not mirrored
      if (dx == 0 && dy == 0) centre = static_cast<std::uint32_t>(texels.size());
      texels.push_back(static_cast<std::uint64_t>(ty) * width + static_cast<std::uint64_t>(tx));
      const double w = std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
      raw.push_back(w);
      sum += w;
    }
  }
  std::vector<float> weights(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) weights[i] = static_cast<float>(raw[i] / sum);
  return weights;
}

WindowManager::WindowManager(format::OnionBtfReader& reader, std::uint32_t size, double sigma, std::uint64_t cacheBytes)
    : reader_(reader), size_(size), sigma_(sigma) {
  const std::uint64_t texelBytes = reader.Header().ValuesPerTexel() * sizeof(float);
  capacity_ = std::max<std::uint64_t>(std::uint64_t{size} * size, cacheBytes / std::max<std::uint64_t>(texelBytes, 1));
}

const std::vector<float>& WindowManager::Texel(std::uint64_t index) {
  auto it = cache_.find(index);
  if (it != cache_.end()) {
    lru_.splice(lru_.begin(), lru_, it->second.second);
    return it->second.first;
  }
  if (cache_.size() >= capacity_) {
    cache_.erase(lru_.back());
    lru_.pop_back();
  }
  std::vector<float> values(reader_.Header().ValuesPerTexel());
  reader_.ReadLinear(index, 1, values);
  ++texelsRead_;
  lru_.push_front(index);
  auto [inserted, ok] = cache_.emplace(index, std::make_pair(std::move(values), lru_.begin()));
  return inserted->second.first;
}

void WindowManager::Load(std::uint64_t texel, Window& window) {
  const auto& h = reader_.Header();
  const std::uint32_t width = h.material.width;
  std::vector<std::uint64_t> texels;
  window.weights = WindowWeights(static_cast<std::uint32_t>(texel % width), static_cast<std::uint32_t>(texel / width),
                                 width, h.material.height, size_, sigma_, texels, window.centre);
  window.samples = h.discretization.ValuesPerChannel();
  window.texels = static_cast<std::uint32_t>(texels.size());
  window.generation = ++generation_;
  Window::Plane& plane = window.planes.at(0);
  plane.channels = h.material.Channels();
  plane.data.resize(texels.size() * h.ValuesPerTexel());
  plane.generation = window.generation;
  for (std::size_t t = 0; t < texels.size(); ++t) {
    const std::vector<float>& values = Texel(texels[t]);
    std::copy(values.begin(), values.end(), plane.data.begin() + static_cast<std::ptrdiff_t>(t * values.size()));
  }
}

}  // namespace btf::compress
