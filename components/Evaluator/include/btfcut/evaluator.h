// The Evaluator's C++ API: load a codeBTF (untrusted input) and evaluate the BTF at random access,
// on OpenCL (generated code, thesis 6.4) or on the C++ path. Only standard headers: links cleanly.
//
// Contract: Material::Load validates every size, index and float of the file before use; any bad
// input throws btf::eval::Error with ErrorCode::kData (or kIo), never crashes, never allocates
// what the file claims before checking it against the file's size. See docs/evaluator.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(_WIN32)
#define BTFCUT_EVAL_API __declspec(dllexport)
#else
#define BTFCUT_EVAL_API __attribute__((visibility("default")))
#endif

namespace btf::eval {

enum class ErrorCode : int {
  kInvalidArgument = 1,  // a caller's mistake: sizes, null pointers, unknown options
  kIo = 2,               // the file could not be read
  kData = 3,             // the file is not a valid codeBTF (truncated, corrupted, unsupported)
  kOpenCL = 4,           // no device, or a build/launch failed (the message has the build log)
  kInternal = 5,
};

class BTFCUT_EVAL_API Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode Code() const { return code_; }

 private:
  ErrorCode code_;
};

enum class Interpolation : int {
  kNearest = 0,    // one leaf value
  kAngular4D = 1,  // linear in thetaV, phiV, alpha, beta: 16 leaf values
  kFull6D = 2,     // and bilinear in x, y: 64 leaf values
};

enum class Wrap : int { kTile = 0, kClamp = 1 };  // texture coordinates outside [0, 1)

enum class Backend : int {
  kAuto = 0,    // OpenCL when a device works, else the C++ path (logged once)
  kOpenCL = 1,  // OpenCL or an error
  kCpu = 2,     // the C++ path only (no OpenCL device touched)
};

// Queries per work-item an OpenCL CPU device gets by default (docs/evaluator.md, session 12:
// 1.0-1.4x on codebooks that stay in cache, 2-3x on random queries at 19 MB); a GPU gets 1.
inline constexpr unsigned kCpuQueriesPerWorkItem = 64;

struct Options {
  Backend backend = Backend::kAuto;
  std::string platform;  // OpenCL platform: index or name substring; empty: any
  std::string device;    // OpenCL device: index or name substring; empty: prefer a GPU
  // Write every generated program to this folder (also $BTFCUT_EVALUATOR_DUMP_DIR) as
  // <material>-<variant>.cl.
  std::string dumpDirectory;
  std::string extraBuildOptions;  // appended to the OpenCL build options (e.g. "-cl-mad-enable")
  unsigned cpuThreads = 0;        // C++ path threads; 0: hardware concurrency
  // Queries each OpenCL work-item evaluates side by side (1 to 64): many on a CPU device, whose
  // cores then keep many codebook misses in flight and run the steps as vector loops; 0: chosen
  // by the device type (kCpuQueriesPerWorkItem on a CPU, 1 on a GPU).
  unsigned openclQueriesPerWorkItem = 0;
  // The C++ path one query at a time: the reference the batched path is tested against (same
  // results, several times slower); for checks and debugging, never needed for correctness.
  bool cpuReferencePath = false;
  // Which material of a set (several materials sharing one codeBTF's codebooks, format version 3):
  // the one called `materialName` when that is not empty, else number `materialIndex` (0-based;
  // 0, the first, by default). A material the file does not hold is kInvalidArgument.
  std::string materialName;
  std::uint32_t materialIndex = 0;
};

struct EvalSettings {
  Interpolation interpolation = Interpolation::kAngular4D;
  Wrap wrap = Wrap::kTile;
};

// One query in the thesis' order (x, y, thetaV, phiV, thetaI, phiI) with btfcut's names
// (docs/coordinates.md): x, y texture coordinates in [0, 1) (texel i covers [i, i+1) / width);
// azimuths in radians from +x towards +y (thesis theta); elevations in radians from the normal
// (thesis phi, 0 = normal, pi/2 = grazing).
struct Query {
  float x = 0, y = 0;
  float viewAzimuth = 0, viewElevation = 0;
  float lightAzimuth = 0, lightElevation = 0;
};

// The same with directions as vectors in the surface frame (z = normal), any non-zero length.
struct CartesianQuery {
  float x = 0, y = 0;
  float view[3] = {0, 0, 1};
  float light[3] = {0, 0, 1};
};

struct LightSample {
  float direction[3] = {0, 0, 1};  // unit, surface frame, upper hemisphere
  float pdf = 0;                   // with respect to solid angle
};

// The light distribution at one (x, y, view): piecewise constant over the Onion-Slices cells of
// the discretization, exactly proportional to the luminance of the nearest-neighbour BTF.
class BTFCUT_EVAL_API LightDistribution {
 public:
  // u1, u2 in [0, 1).
  LightSample Sample(float u1, float u2) const;
  // Density (solid angle) of drawing `light` (any length); 0 below the horizon.
  float Pdf(const float light[3]) const;
  // Luminance integrated over the hemisphere (0: the distribution is uniform instead).
  double Total() const { return total_; }

 private:
  friend class Material;
  // The same table seen from another view azimuth (a batch's query at the same texel and nearest
  // view sample: same cells, rotated with the view).
  LightSample SampleFrom(float viewAzimuth, float u1, float u2) const;
  float PdfFrom(float viewAzimuth, const float light[3]) const;
  float viewAzimuth_ = 0;
  std::vector<float> alphaEdges_, sinBetaEdges_, betaEdges_;
  std::vector<double> cdf_;  // over cells, alpha-major
  std::vector<float> density_;
  double total_ = 0;
};

struct MaterialInfo {
  std::string name;
  std::uint32_t width = 0, height = 0;
  std::vector<std::string> channelNames;
  bool hdr = false;
  std::uint32_t counts[4] = {};  // samples of thetaV, phiV, alpha, beta
  std::uint32_t nodes = 0;
  std::uint64_t codebookBytes = 0;     // unpacked codebooks in memory (and on the device)
  std::vector<std::string> materials;  // every material of the file, in order (one for most files)
  std::uint32_t materialIndex = 0;     // which of them this is (`name` is materials[materialIndex])
};

class BTFCUT_EVAL_API Material {
 public:
  static Material Load(const std::string& path, const Options& options = {});
  // The names of the materials a codeBTF holds, in order (validates the file like Load).
  static std::vector<std::string> ListMaterials(const std::string& path);
  Material(Material&&) noexcept;
  Material& operator=(Material&&) noexcept;
  ~Material();

  const MaterialInfo& Info() const;
  std::uint32_t Channels() const;
  bool UsesOpenCL() const;
  std::string DeviceName() const;  // "" on the C++ path
  // Queries each OpenCL work-item evaluates (Options::openclQueriesPerWorkItem as resolved for
  // this device and file); 0 on the C++ path.
  unsigned OpenClQueriesPerWorkItem() const;

  // out: queries.size() x Channels() floats (linear, the material's channels).
  void Evaluate(std::span<const Query> queries, std::span<float> out, const EvalSettings& s = {});
  void Evaluate(std::span<const CartesianQuery> queries, std::span<float> out, const EvalSettings& s = {});
  // The C++ path regardless of the backend: the reference the OpenCL path is tested against.
  void EvaluateCpu(std::span<const Query> queries, std::span<float> out, const EvalSettings& s = {}) const;
  void EvaluateCpu(std::span<const CartesianQuery> queries, std::span<float> out, const EvalSettings& s = {}) const;
  // The image kernel (OpenCL only, at most 4 channels): coordsA holds width x height RGBA float
  // texels (x, y, viewAzimuth, viewElevation), coordsB (lightAzimuth, lightElevation, -, -); out
  // gets RGBA floats (missing channels 0, alpha 1).
  void EvaluateImage(std::uint32_t width, std::uint32_t height, std::span<const float> coordsA,
                     std::span<const float> coordsB, std::span<float> out, const EvalSettings& s = {});

  LightDistribution LightDistributionAt(float x, float y, float viewAzimuth, float viewElevation,
                                        Wrap wrap = Wrap::kTile) const;
  // LightDistributionAt(...).Sample / .Pdf for a batch (the view vectors of CartesianQuery; the
  // light is ignored by SampleLights): queries at the same texel and nearest view sample share
  // one tabulation, which is what makes a renderer's wavefront affordable. u1, u2, out: one per query.
  void SampleLights(std::span<const CartesianQuery> queries, std::span<const float> u1, std::span<const float> u2,
                    std::span<LightSample> out, Wrap wrap = Wrap::kTile) const;
  void LightPdfs(std::span<const CartesianQuery> queries, std::span<float> out, Wrap wrap = Wrap::kTile) const;

  // The generated OpenCL C program for an interpolation mode (built or not).
  std::string GeneratedSource(Interpolation interpolation) const;
  // Seconds: reading and unpacking the file; building programs so far (OpenCL).
  double LoadSeconds() const;
  double BuildSeconds() const;
  // Device time of the last OpenCL Evaluate (kernel only, from profiling events); 0 on the C++ path.
  double LastKernelSeconds() const;

 private:
  struct Impl;
  explicit Material(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace btf::eval
