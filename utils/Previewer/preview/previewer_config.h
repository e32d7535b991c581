// The Previewer's XML, parsed in one place into typed values: <Sampler>, <Rasterizer> (with a
// <Scene>, which may come from data/scenes/ through src=), <Output>, <Render>; or <Quality>.
#pragma once

#include "btfcut/config/config.h"
#include "preview/codebtf_sampler.h"
#include "preview/data_samplers.h"
#include "preview/debug_sampler.h"
#include "preview/dump_sampler.h"
#include "preview/output.h"
#include "preview/pattern_rasterizer.h"
#include "preview/renderer.h"
#include "preview/scene.h"

#include <optional>
#include <string>
#include <variant>

namespace btf::preview {

using SamplerConfig = std::variant<TempBtfSamplerOptions, OnionBtfSamplerOptions, DebugSamplerOptions,
                                   DumpSamplerOptions, CodeBtfSamplerOptions>;

struct FileRasterConfig {
  std::string file;
};
// <Rasterizer type="opengl">: the same <Scene>, rasterized through OpenGL (preview/opengl_rasterizer.h),
// which also takes <Object type="mesh" file="x.obj"/>.
struct OpenGlSceneConfig {
  Scene scene;
};
using RasterizerConfig = std::variant<Scene, TexelsPattern, AngularPattern, FileRasterConfig, OpenGlSceneConfig>;

// <Quality reference= test= dynamicRange= difference= differenceScale=/>: compares two images.
struct QualityConfig {
  std::string reference;
  std::string test;
  double dynamicRange = 1.0;
  std::string difference;        // optional |a - b| * differenceScale image (PNG or EXR)
  float differenceScale = 4.0f;  // Appendix B shows differences x4
};

// <Compare original= compressed= outDir= interpolation= ...> with one or more <Scene>: renders the
// standard scene from the original (tempBTF or onionBTF, told apart by the file's magic) and from
// the codeBTF, then writes both images, their difference and MSSIM / PSNR (compare.h).
struct CompareConfig {
  std::string original;
  std::string compressed;
  std::string outDir;
  eval::Interpolation interpolation = eval::Interpolation::kAngular4D;
  eval::Backend backend = eval::Backend::kAuto;
  std::vector<Scene> scenes;     // rendered in order; their sub-images are tiled into one image
  double exposure = 0.0;         // PNG tone mapping (output.h)
  float differenceScale = 4.0f;  // Appendix B
  int columns = 0;               // sub-images per row; 0: one row
};

struct PreviewerConfig {
  std::optional<QualityConfig> quality;  // set: compare images, nothing else
  std::optional<CompareConfig> compare;  // set: render original vs codeBTF and compare
  SamplerConfig sampler;
  RasterizerConfig rasterizer;
  OutputOptions output;
  RenderOptions render;
};

PreviewerConfig ParsePreviewerConfig(const config::Node& previewer);
// <Scene> on its own (tests, generated scenes).
Scene ParseScene(const config::Node& scene);
// <Sampler> on its own (previewer_int reads the same element).
SamplerConfig ParseSamplerConfig(const config::Node& sampler);

}  // namespace btf::preview
