// Transform coding of one channel's texel x sample matrix: the encoder core of the factor stage
// (issue 11; docs/accuracy-vs-time.md, "A transform-coded stage, prototyped", whose numpy
// prototype this is in C++).
//
// The matrix is factored as mean + sum_k (sigma_k u_k) v_k^T (truncated SVD), and both factors are
// coded on ONE uniform step: sigma_k v_k (the basis, whose error reaches the values through the
// unit vector u_k) and the coefficients refitted by least squares to the quantized basis (sigma_k
// u_k, whose error reaches them through the unit vector v_k). One step therefore gives every
// element the same error-per-bit slope (high-rate reverse water-filling), and a component whose
// scaled basis rounds to zero everywhere is dropped: the step chooses K as well as the precision.
// The mean is coded at 8 bits between its minimum and maximum, as the PCA baseline's vectors are.
//
// Decoding needs integers and one float per component:
//   value(t, s) = mean(s) + sum_k scale_k * coefficientCode(k, t) * basisCode(k, s)
// with scale_k = step^2 / sigma_k.
#pragma once

#include "btfcut/factor/coded_channel.h"
#include "btfcut/factor/truncated_svd.h"

#include <cstdint>
#include <vector>

namespace btf::factor {

struct TransformCodingOptions {
  // The quantization step of every element of sigma u and sigma v (in the channel's units).
  double step = 0.1;
  // At most this many components; the step usually drops components before (0: no cap).
  std::uint32_t maxComponents = 64;
  SvdMethod svd = SvdMethod::kAuto;
  std::uint64_t seed = 1;
};

// Codes `x` (texels x samples, the channel's values; not centred). Throws btf::Error for a step
// that is not finite and positive, a value that is not finite, or a step so small that a code
// would not fit 31 bits.
CodedChannel EncodeChannel(const RowMatrix& x, const TransformCodingOptions& options);

// The decoded texels x samples matrix (float), the reference the decoders are tested against.
RowMatrix DecodeChannel(const CodedChannel& coded);

// The payload as the prototype counts it: the 8-bit mean, 8 bytes of range, and per component
// the deflated (zlib, level 9) basis and coefficient codes at the smallest width that holds
// them (8, 16 or 32 bits) plus 8 bytes (scale and count). A file adds its own header.
std::uint64_t CodedBytes(const CodedChannel& coded);

}  // namespace btf::factor
