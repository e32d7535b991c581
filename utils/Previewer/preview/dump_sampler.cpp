// Dump sampler: a pass-through to RasterFileWriter, committed only when the whole render succeeded.
#include "preview/dump_sampler.h"

#include "btfcut/errors.h"

#include <algorithm>

namespace btf::preview {

DumpSampler::DumpSampler(DumpSamplerOptions options) : options_(std::move(options)) {
  info_.name = "dump";
  info_.channelNames = {"Y"};
  info_.texture = options_.texture;
  info_.wantsRaster = true;
}

void DumpSampler::Prepare(int width, int height, std::vector<std::string> labels, std::vector<int> passCounts) {
  writer_ = std::make_unique<RasterFileWriter>(options_.file, width, height, std::move(labels), std::move(passCounts));
}

void DumpSampler::Evaluate(std::span<const BtfCoordinate> /*coords*/, std::span<float> out) const {
  std::fill(out.begin(), out.end(), 0.0f);
}

void DumpSampler::ObservePass(int /*subImage*/, int /*pass*/, const LightPass& lightPass) {
  if (!writer_) throw InternalError("DumpSampler::Prepare() was not called");
  writer_->Append(lightPass);
}

void DumpSampler::Finish() {
  if (writer_) writer_->Commit();
}

}  // namespace btf::preview
