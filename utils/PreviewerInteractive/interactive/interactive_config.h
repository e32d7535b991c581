// previewer_int's XML (<PreviewerInteractive>): the Previewer's <Sampler> (any type it knows,
// codeBTF through the Evaluator included), a <Scene> whose first camera and lightings start the
// view, and <View>.
#pragma once

#include "btfcut/config/config.h"
#include "preview/previewer_config.h"

#include <optional>

namespace btf::preview {

enum class LightingMode { kDirectional, kEnvironment };
enum class Interpolation { k4D, k6D };  // 4D: angular only (nearest texel); 6D: and bilinear in x, y

struct ViewOptions {
  LightingMode lighting = LightingMode::kDirectional;
  Interpolation interpolation = Interpolation::k6D;
  double exposure = 0.0;          // stops, as the Previewer's PNG
  int threads = 2;                // evaluation threads of the C++ samplers
  double orbitDegPerFrame = 0.0;  // scripted runs: turn the camera by this much each frame
};

struct InteractiveConfig {
  SamplerConfig sampler;
  Scene scene;
  ViewOptions view;
};

InteractiveConfig ParseInteractiveConfig(const config::Node& node);

}  // namespace btf::preview
