// How often the rotating and mirroring modifiers were used: per node with modifiers, its tokens
// and how many of them carry a variant other than the identity (log and --report "modifiers").
#pragma once

#include "compress/pipeline.h"

#include <nlohmann/json.hpp>

namespace btf::compress {

void LogModifierUse(const Pipeline& pipeline);
nlohmann::json ModifierUseJson(const Pipeline& pipeline);

}  // namespace btf::compress
