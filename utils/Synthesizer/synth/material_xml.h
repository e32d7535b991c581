// Material XML -> Material: the only place that reads the format (docs/synthesizer.md).
// Strict: unknown elements or attributes, bad values and inconsistent settings are ConfigErrors.
#pragma once

#include "btfcut/config/config.h"
#include "synth/material.h"

#include <string>
#include <string_view>

namespace btf::synth {

// <BTFCut version="1.0"><Material ...>...</Material></BTFCut>.
Material LoadMaterial(const std::string& path, const config::Markers& markers);
Material ParseMaterial(const config::Document& document);
// For tests and generated materials; `fileName` appears in error messages.
Material ParseMaterialXml(std::string_view xml, const std::string& fileName, const config::Markers& markers);

}  // namespace btf::synth
