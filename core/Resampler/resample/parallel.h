// A minimal parallel loop over [0, count) in contiguous chunks, for the few hot loops of the
// Resampler (weights, texel products). Exceptions of a worker are rethrown on the caller's thread.
#pragma once

#include <cstddef>
#include <functional>

namespace btf::resample {

// body(begin, end) runs on up to `threads` threads (the caller's included); threads <= 1 or a small
// count runs inline.
void ParallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace btf::resample
