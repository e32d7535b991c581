// An upper bound on the magnitude of every value a codeBTF decodes to, node by node and channel by
// channel, from its unpacked codebooks: the load-time guarantee that decoding and interpolating it
// stays finite. Each value is finite on its own (UnpackCodebooks), but a chain of scaling
// coefficients, or LogLuv's exp2, can still overflow to infinity, and 0 * inf in an interpolation
// weight is the NaN a renderer then meets (found by fuzzing: a scale of 1.7e38 behind a checksum).
#pragma once

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/codebook.h"

#include <optional>
#include <string>
#include <vector>

namespace btf::mlvq {

// Far above any measured radiance (HDR captures reach ~1e6) and far below FLT_MAX (3.4e38), so a
// sum of up to 1e8 such values (interpolation corners, a light distribution's directions) is finite.
inline constexpr double kMaxDecodedMagnitude = 1e30;

struct DecodedBoundsProblem {
  std::uint32_t node = 0;
  std::string message;
};

// Per node, the largest |value| of each of its channels after its own scaling (or transform).
std::vector<std::vector<double>> DecodedBounds(const format::CodeBtf& code, const std::vector<Codebook>& books);

// The first node (children before parents) whose bound passes kMaxDecodedMagnitude, if any.
std::optional<DecodedBoundsProblem> CheckDecodedBounds(const format::CodeBtf& code, const std::vector<Codebook>& books);

}  // namespace btf::mlvq
