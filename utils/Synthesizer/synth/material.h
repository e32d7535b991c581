// A synthetic BTF material: every effect of the model and the data set to write, as typed values.
// Built from XML by LoadMaterial (material_xml.cpp) or directly in code by tests; see docs/synthesizer.md.
#pragma once

#include "synth/directions.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::synth {

// Spatial patterns shared by albedo and height field; `scale` is the feature size in texels.
enum class Pattern { kConstant, kNoise, kWeave, kTiles, kImage };

struct AlbedoParams {
  Pattern pattern = Pattern::kConstant;
  std::vector<float> colorA;  // per channel (size == channels); pattern value 0 / warp / tile
  std::vector<float> colorB;  // per channel; pattern value 1 / weft / grout
  double scale = 8.0;
  int octaves = 3;         // noise only
  double grout = 1.0;      // tiles only: grout width in texels
  std::string file;        // image only: read through btf::image::ReadFloat, tiled
  double fileGamma = 1.0;  // image only: linear = stored^fileGamma
  // Mix A..B geometrically (A^(1-t) B^t) instead of linearly: an albedo spanning decades (HDR
  // stress cases) then covers every decade evenly instead of sitting near the brighter end.
  bool logMix = false;
  // Brightness that drifts across the sample: a factor ramping linearly from 1 - drift at texel
  // (0, 0) to 1 + drift at the far corner. No period and no repeat, so texel statistics differ
  // across the sample as on real surfaces (wear, lighting of the scan); 0 = off.
  double drift = 0.0;
};

// Height in texel widths, zero mean. Off (enabled = false): flat, nothing is computed.
struct HeightFieldParams {
  bool enabled = false;
  Pattern pattern = Pattern::kNoise;  // kNoise, kWeave or kTiles
  double amplitude = 1.0;             // peak-to-peak height in texels
  double scale = 8.0;
  int octaves = 3;
  bool parallax = true;  // texel lookup shifted by height * tan(view elevation)
  bool masking = false;  // exact first hit of the view ray instead (needs parallax)
  bool shadows = true;   // ray-march towards the light
  bool normals = true;   // shading normals from the height gradient
};

enum class LobeModel { kGgx, kLafortune };

struct SpecularLobe {
  LobeModel model = LobeModel::kGgx;
  std::vector<float> color;                                // per channel: Schlick F0 (fresnel) or plain scale
  double alphaX = 0.2;                                     // GGX roughness along the tangent
  double alphaY = 0.2;                                     // ... and along the bitangent
  double rotation = 0.0;                                   // radians: tangent azimuth in the surface plane
  bool fresnel = true;                                     // GGX only
  double cx = -1.0, cy = -1.0, cz = 1.0, exponent = 20.0;  // Lafortune only
  // GGX only: spatially varying roughness. Per texel both alphas are multiplied by
  // (1 + roughnessVariation (2 n - 1)) (n: value noise of feature size roughnessScale, in [0, 1])
  // and by (1 + roughnessDrift (2 x / (width - 1) - 1)) (a ramp across the sample). 0 = off.
  double roughnessVariation = 0.0;
  double roughnessScale = 8.0;
  double roughnessDrift = 0.0;
  bool VariesSpatially() const { return roughnessVariation > 0.0 || roughnessDrift > 0.0; }
};

// Light bleeding: diffuse irradiance = (1 - fraction) E + fraction * Gaussian(E, radius).
struct SubsurfaceParams {
  bool enabled = false;
  double radius = 1.5;  // Gaussian sigma in texels
  double fraction = 0.5;
};

enum class Layout { kUbo2003, kUtia, kAtrium };
enum class ImageFormat { kJpeg, kPng, kExr, kHdr };
enum class ColorSpace { kRgb, kXyz };

struct OutputParams {
  Layout layout = Layout::kUbo2003;
  ImageFormat format = ImageFormat::kJpeg;
  double gamma = 2.2;                        // JPEG: stored = linear^(1/gamma)
  ColorSpace colorSpace = ColorSpace::kRgb;  // EXR, 3 channels only
  double intensity = 1.0;                    // light irradiance at normal incidence ...
  double exposure = 0.0;                     // ... times 2^exposure (stops)
  std::vector<std::string> channelNames;     // EXR; empty: R,G,B / X,Y,Z / Y / S0..Sn
  double LightScale() const;
};

struct DirectionPair {
  int view = 0;   // index into Material::views
  int light = 0;  // index into Material::lights
};

// Faults of real data sets, for the error paths of readers. Applied by the writer only: the
// renderer always returns the clean ground truth.
struct DefectParams {
  double noiseSigma = 0.0;  // additive Gaussian, linear units, seeded per file
  std::uint32_t noiseSeed = 0;
  int jpegQuality = 95;                   // low values give block artefacts
  std::vector<DirectionPair> missing;     // not written (their running numbers stay unused)
  std::vector<DirectionPair> duplicates;  // written a second time under another name
};

struct Material {
  std::string name = "material";
  int width = 32;
  int height = 32;
  int channels = 3;
  std::uint32_t seed = 1;
  AlbedoParams albedo;
  HeightFieldParams heightField;
  std::vector<SpecularLobe> specular;  // empty: no specular
  SubsurfaceParams subsurface;
  OutputParams output;
  std::vector<Direction> views;
  std::vector<Direction> lights;
  DefectParams defects;
  // Per-channel radiance added to every sample whatever the view and light (a self-luminous
  // surface). With a black albedo it is the only way to a BTF constant in every dimension.
  // Empty: none.
  std::vector<float> emission;
};

// A grey diffuse material with defaults everywhere and the 81 x 81 directions (a base for tests).
Material DefaultMaterial(int width, int height, int channels);

// Checks what the type system cannot (vector sizes, ranges, layout/format combinations); throws
// btf::Error naming the field. LoadMaterial has already done it, with file:line.
void Validate(const Material& material);

}  // namespace btf::synth
