// The precomputed path's per-batch work: one sparse product per texel, texels split over threads.
// Memory traffic per texel is its input record (a few times, from cache) and its output record.
#include "resample/weighted_interpolator.h"

#include "btfcut/errors.h"
#include "resample/parallel.h"

namespace btf::resample {

void WeightedInterpolator::Resample(std::span<const float> texels, std::size_t count, std::span<float> out) {
  BTF_CHECK(texels.size() >= count * samplesPerTexel_);
  BTF_CHECK(out.size() >= count * valuesPerTexel_);
  ParallelFor(count, config_.threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
      weights_.Apply(texels.data() + t * samplesPerTexel_, channels_, config_.clampNegative,
                     out.data() + t * valuesPerTexel_);
  });
}

}  // namespace btf::resample
