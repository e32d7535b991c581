// The interactive previewer's window loop (thesis 6.5.1, Fig. 6.11): OpenGL rasterizes the scene
// into BTF coordinates, a sampler (Evaluator or onionBTF/tempBTF) evaluates them, the image goes
// back to OpenGL as a texture on a full-screen quad.
#pragma once

#include "interactive/interactive_config.h"

#include <string>

namespace btf::preview {

struct ScriptOptions {
  int frames = 0;          // > 0: close after this many frames (scripted runs, tests)
  std::string screenshot;  // PNG of the window's last frame
};

struct ViewerStats {
  int frames = 0;
  double meanFrameSeconds = 0.0;          // whole frame: G-buffer, evaluation, upload, draw
  double meanRasterSeconds = 0.0;         // G-buffer draw + read-back
  double meanSampleSeconds = 0.0;         // evaluation and accumulation
  double evaluationsPerSecond = 0.0;      // over all frames' sampling time
  std::uint64_t evaluationsPerFrame = 0;  // of the last frame
  std::string driver;
  std::string sampler;
};

ViewerStats RunViewer(const InteractiveConfig& config, const ScriptOptions& script);

int InteractiveMain(int argc, char** argv);

}  // namespace btf::preview
