// Internal: the checks behind Validate(), returning the problem instead of throwing, so that the
// XML loader can report it at the right file:line. Empty string: no problem.
#pragma once

#include "synth/material.h"

#include <string>

namespace btf::synth {

std::string FindProblem(const Material& material);
std::string FindOutputProblem(const OutputParams& output, int channels);

}  // namespace btf::synth
