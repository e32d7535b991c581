// The fingerprint of a resumable Compressor run (stateBTF): derived from the effective <Compressor>
// configuration, the inputs' bytes and the format versions, so that no setting can be forgotten.
#pragma once

#include "compress/compressor_config.h"

#include <string>
#include <string_view>
#include <vector>

namespace btf::compress {

// A setting's key without the [..] that tell instances apart: "Compressor/Pipeline/Node@threshold".
std::string SettingName(const std::string& key);

// Settings that cannot change the codeBTF's bytes, by SettingName:
// where snapshots go and how often, the input and output paths (the inputs enter by content),
// the comparison images' folder and the window cache's size (memory only).
const std::vector<std::string_view>& ResumeFreeSettings();

// One "key = value" line per setting: every attribute and text of config.where (its Flatten())
// except ResumeFreeSettings(), then per material its size and CRC-32, the backend, and the
// codeBTF and stateBTF format versions. Reads every input once (only runs that snapshot or resume).
std::string RunFingerprint(const CompressorConfig& config, const std::string& backend);

// Empty when equal; else the first setting that differs, named by its key:
// "Compressor/Pipeline/CompareUnit[id=ssim]@candidates: '2' in the snapshot, '3' now".
std::string FingerprintDifference(const std::string& snapshot, const std::string& now);

}  // namespace btf::compress
