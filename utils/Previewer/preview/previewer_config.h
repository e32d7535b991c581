// The Previewer's XML, parsed in one place into typed values: <Sampler>, <Rasterizer> (with a
// <Scene>, which may come from data/scenes/ through src=), <Output>, <Render>; or <Quality>.
#pragma once

#include "btfcut/config/config.h"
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

using SamplerConfig = std::variant<TempBtfSamplerOptions, OnionBtfSamplerOptions, DebugSamplerOptions, DumpSamplerOptions>;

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

struct PreviewerConfig {
  std::optional<QualityConfig> quality;  // set: compare images, nothing else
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
