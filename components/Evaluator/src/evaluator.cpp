// The public C++ API over the model, the C++ path and the OpenCL path: argument checks, backend
// choice with fallback, threading of the C++ path, and btf:: errors mapped to eval::Error.
#include "btfcut/evaluator.h"

#include "batch_decoder.h"
#include "factor_opencl_path.h"
#include "model.h"
#include "opencl_path.h"
#include "query_coords.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/opencl/device_selection.h"
#include "common/onion_slices.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>
#include <unordered_map>

namespace btf::eval {

namespace {

template <typename F>
auto Translate(F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const eval::Error&) {
    throw;
  } catch (const DataError& e) {
    throw eval::Error(ErrorCode::kData, e.what());
  } catch (const IoError& e) {
    throw eval::Error(ErrorCode::kIo, e.what());
  } catch (const OpenCLError& e) {
    throw eval::Error(ErrorCode::kOpenCL, e.what());
  } catch (const opencl::DeviceNotFoundError& e) {
    throw eval::Error(ErrorCode::kOpenCL, e.what());
  } catch (const UsageError& e) {
    throw eval::Error(ErrorCode::kInvalidArgument, e.what());
  } catch (const btf::Error& e) {
    throw eval::Error(ErrorCode::kInternal, e.what());
  } catch (const std::bad_alloc&) {
    throw eval::Error(ErrorCode::kInternal, "out of memory");
  } catch (const std::exception& e) {
    throw eval::Error(ErrorCode::kInternal, e.what());
  }
}

void CheckSizes(std::size_t queries, std::size_t outputs, std::uint32_t channels) {
  if (outputs != queries * channels) {
    throw eval::Error(ErrorCode::kInvalidArgument,
                      fmt::format("output holds {} floats; {} queries of {} channels need {}", outputs, queries,
                                  channels, queries * channels));
  }
}

int Mode(Interpolation i) {
  const int m = static_cast<int>(i);
  if (m < BTF_INTERP_NEAREST || m > BTF_INTERP_FULL) {
    throw eval::Error(ErrorCode::kInvalidArgument, fmt::format("unknown interpolation {}", m));
  }
  return m;
}

int WrapMode(Wrap w) {
  const int m = static_cast<int>(w);
  if (m != BTF_WRAP_TILE && m != BTF_WRAP_CLAMP) {
    throw eval::Error(ErrorCode::kInvalidArgument, fmt::format("unknown wrap mode {}", m));
  }
  return m;
}

// Weights of the channels in the luminance importance sampling follows.
std::vector<float> LuminanceWeights(const format::CodeBtf& code) {
  const auto& m = code.material;
  const std::uint32_t n = m.Channels();
  if (n == 3 && m.colorSpace == "linear-rec709") return {0.2126f, 0.7152f, 0.0722f};
  if (n == 3 && m.colorSpace == "xyz") return {0.0f, 1.0f, 0.0f};
  return std::vector<float>(n, 1.0f / static_cast<float>(n));
}

}  // namespace

struct Material::Impl {
  Options options;
  Model model;
  std::unique_ptr<mlvq::PointDecoder> cpu;   // the decode reference (Options::cpuReferencePath)
  std::unique_ptr<BatchDecoder> batches[3];  // by BTF_INTERP_* mode
  std::unique_ptr<OpenClPath> cl;
  std::unique_ptr<FactorOpenClPath> factorCl;  // a factor-coded material's OpenCL path
  MaterialInfo info;
  std::vector<float> luminance;
  double loadSeconds = 0;

  // One query's value from its taps (the light tabulation's path).
  void EvaluateCoords(const Coords& c, int mode, float* out, std::vector<float>& scratch) const {
    if (model.factor) return model.factor->EvaluateTaps(std::span(&c, 1), mode, std::span(out, model.channels));
    scratch.resize(cpu->ScratchSize());
    cpu->Evaluate(c, mode, out, scratch.data());
  }

  // records: 6 (spherical) or 8 (Cartesian) floats per query.
  void RunCpu(const float* records, std::size_t count, bool cartesian, int mode, int wrap, float* out) const {
    const std::uint32_t channels = model.channels;
    const std::size_t stride = RecordFloats(cartesian);
    const auto work = [&](std::size_t begin, std::size_t end) {
      if (model.factor) {  // the reference path too: the factor decoder is its own reference
        std::vector<Coords> coords(kQueryBatch);
        for (std::size_t i = begin; i < end; i += kQueryBatch) {
          const std::size_t n = std::min(kQueryBatch, end - i);
          QueryCoordsBatch(model, records + i * stride, n, cartesian, mode, wrap, coords.data());
          model.factor->EvaluateTaps(std::span(coords.data(), n), mode, std::span(out + i * channels, n * channels));
        }
        return;
      }
      if (options.cpuReferencePath) {
        std::vector<float> scratch(cpu->ScratchSize());
        for (std::size_t i = begin; i < end; ++i) {
          cpu->Evaluate(QueryCoords(model, records + i * stride, cartesian, mode, wrap), mode, out + i * channels,
                        scratch.data());
        }
        return;
      }
      static_assert(kQueryBatch == BatchDecoder::kBatch);
      const BatchDecoder& batch = *batches[static_cast<std::size_t>(mode)];
      BatchDecoder::Scratch scratch = batch.MakeScratch();
      Coords* coords = BatchDecoder::Queries(scratch);
      for (std::size_t i = begin; i < end; i += BatchDecoder::kBatch) {
        const std::size_t n = std::min(BatchDecoder::kBatch, end - i);
        QueryCoordsBatch(model, records + i * stride, n, cartesian, mode, wrap, coords);
        batch.Evaluate(n, out + i * channels, scratch);
      }
    };
    unsigned threads = options.cpuThreads ? options.cpuThreads : std::thread::hardware_concurrency();
    threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(count / 4096 + 1)));
    if (threads == 1) return work(0, count);
    std::vector<std::thread> pool;
    const std::size_t chunk = (count + threads - 1) / threads;
    for (unsigned t = 0; t < threads; ++t) {
      const std::size_t begin = std::min(count, t * chunk), end = std::min(count, begin + chunk);
      pool.emplace_back(work, begin, end);
    }
    for (auto& th : pool) th.join();
  }
};

Material::Material(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Material::Material(Material&&) noexcept = default;
Material& Material::operator=(Material&&) noexcept = default;
Material::~Material() = default;

Material Material::Load(const std::string& path, const Options& options) {
  return Translate([&] {
    const int backend = static_cast<int>(options.backend);
    if (backend < 0 || backend > 2) {
      throw eval::Error(ErrorCode::kInvalidArgument, fmt::format("unknown backend {}", backend));
    }
    if (options.openclQueriesPerWorkItem > kMaxQueriesPerItem) {
      throw eval::Error(ErrorCode::kInvalidArgument,
                        fmt::format("openclQueriesPerWorkItem {}: expected 0 (by device type) to {}",
                                    options.openclQueriesPerWorkItem, kMaxQueriesPerItem));
    }
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    const auto start = std::chrono::steady_clock::now();
    impl->model = LoadModel(path, options.materialName, options.materialIndex);
    const bool factorCoded = impl->model.factor != nullptr;
    if (!factorCoded) {
      impl->cpu = std::make_unique<mlvq::PointDecoder>(impl->model.code.pipeline, impl->model.books, impl->model.counts,
                                                       impl->model.width);
      for (int mode : {BTF_INTERP_NEAREST, BTF_INTERP_ANGULAR, BTF_INTERP_FULL}) {
        impl->batches[mode] = std::make_unique<BatchDecoder>(impl->model, mode);
      }
    }
    impl->loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Model& m = impl->model;
    MaterialInfo& info = impl->info;
    info.name = m.code.material.name;
    info.width = m.width;
    info.height = m.height;
    info.channelNames = m.code.material.channelNames;
    info.hdr = m.code.material.dynamicRange == DynamicRange::kHdr;
    for (int k = 0; k < 4; ++k) info.counts[k] = m.counts[k];
    info.nodes = static_cast<std::uint32_t>(m.code.pipeline.nodes.size());
    info.codebookBytes = m.codebookBytes;
    info.materials = m.materials;
    info.materialIndex = m.materialIndex;
    impl->luminance = LuminanceWeights(m.code);
    if (options.backend != Backend::kCpu) {
      try {
        if (factorCoded) {
          impl->factorCl = std::make_unique<FactorOpenClPath>(impl->model, options);
        } else {
          impl->cl = std::make_unique<OpenClPath>(impl->model, options);
        }
      } catch (const btf::Error& e) {
        if (options.backend == Backend::kOpenCL) throw;
        if (log::FirstTime("evaluator-no-opencl")) {
          log::Warn("evaluator: OpenCL unavailable ({}); using the C++ path", e.what());
        }
      }
    }
    return Material(std::move(impl));
  });
}

std::vector<std::string> Material::ListMaterials(const std::string& path) {
  return Translate([&] {
    const format::CodeBtf code = format::ReadCodeBtf(path);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < code.MaterialCount(); ++i) names.push_back(code.MaterialAt(i).name);
    return names;
  });
}

const MaterialInfo& Material::Info() const { return impl_->info; }
std::uint32_t Material::Channels() const { return impl_->model.channels; }
bool Material::UsesOpenCL() const { return impl_->cl != nullptr || impl_->factorCl != nullptr; }
std::string Material::DeviceName() const {
  return impl_->cl ? impl_->cl->DeviceName() : impl_->factorCl ? impl_->factorCl->DeviceName() : "";
}
unsigned Material::OpenClQueriesPerWorkItem() const {
  return impl_->cl ? impl_->cl->QueriesPerItem() : impl_->factorCl ? 1u : 0u;
}
double Material::LoadSeconds() const { return impl_->loadSeconds; }
double Material::BuildSeconds() const {
  return impl_->cl ? impl_->cl->BuildSeconds() : impl_->factorCl ? impl_->factorCl->BuildSeconds() : 0.0;
}
double Material::LastKernelSeconds() const {
  return impl_->cl ? impl_->cl->LastKernelSeconds() : impl_->factorCl ? impl_->factorCl->LastKernelSeconds() : 0.0;
}

void Material::Evaluate(std::span<const Query> queries, std::span<float> out, const EvalSettings& s) {
  Translate([&] {
    CheckSizes(queries.size(), out.size(), Channels());
    const int mode = Mode(s.interpolation), wrap = WrapMode(s.wrap);
    static_assert(sizeof(Query) == RecordFloats(false) * sizeof(float));
    const float* records = reinterpret_cast<const float*>(queries.data());
    if (impl_->cl) return impl_->cl->Evaluate(records, queries.size(), false, mode, wrap, out.data());
    if (impl_->factorCl) return impl_->factorCl->Evaluate(records, queries.size(), false, mode, wrap, out.data());
    impl_->RunCpu(records, queries.size(), false, mode, wrap, out.data());
  });
}

void Material::Evaluate(std::span<const CartesianQuery> queries, std::span<float> out, const EvalSettings& s) {
  Translate([&] {
    CheckSizes(queries.size(), out.size(), Channels());
    const int mode = Mode(s.interpolation), wrap = WrapMode(s.wrap);
    static_assert(sizeof(CartesianQuery) == RecordFloats(true) * sizeof(float));
    const float* records = reinterpret_cast<const float*>(queries.data());
    if (impl_->cl) return impl_->cl->Evaluate(records, queries.size(), true, mode, wrap, out.data());
    if (impl_->factorCl) return impl_->factorCl->Evaluate(records, queries.size(), true, mode, wrap, out.data());
    impl_->RunCpu(records, queries.size(), true, mode, wrap, out.data());
  });
}

void Material::EvaluateCpu(std::span<const Query> queries, std::span<float> out, const EvalSettings& s) const {
  Translate([&] {
    CheckSizes(queries.size(), out.size(), Channels());
    impl_->RunCpu(reinterpret_cast<const float*>(queries.data()), queries.size(), false, Mode(s.interpolation),
                  WrapMode(s.wrap), out.data());
  });
}

void Material::EvaluateCpu(std::span<const CartesianQuery> queries, std::span<float> out, const EvalSettings& s) const {
  Translate([&] {
    CheckSizes(queries.size(), out.size(), Channels());
    impl_->RunCpu(reinterpret_cast<const float*>(queries.data()), queries.size(), true, Mode(s.interpolation),
                  WrapMode(s.wrap), out.data());
  });
}

void Material::EvaluateImage(std::uint32_t width, std::uint32_t height, std::span<const float> coordsA,
                             std::span<const float> coordsB, std::span<float> out, const EvalSettings& s) {
  Translate([&] {
    const std::size_t n = std::size_t{width} * height * 4;
    if (coordsA.size() != n || coordsB.size() != n || out.size() != n) {
      throw eval::Error(ErrorCode::kInvalidArgument, "EvaluateImage: every image needs width x height x 4 floats");
    }
    if (impl_->model.factor) {
      throw eval::Error(ErrorCode::kInvalidArgument, "EvaluateImage: a factor-coded material has no image kernel yet");
    }
    if (!impl_->cl) throw eval::Error(ErrorCode::kOpenCL, "EvaluateImage needs the OpenCL path");
    if (Channels() > 4) throw eval::Error(ErrorCode::kInvalidArgument, "EvaluateImage: more than 4 channels");
    impl_->cl->EvaluateImage(width, height, coordsA.data(), coordsB.data(), Mode(s.interpolation), WrapMode(s.wrap),
                             out.data());
  });
}

std::string Material::GeneratedSource(Interpolation interpolation) const {
  return Translate([&] {
    Mode(interpolation);                                                // validates it
    if (impl_->model.factor) return FactorProgramSource(impl_->model);  // one program for every mode
    return GenerateProgram(impl_->model, Mode(interpolation)).source;
  });
}

// Importance sampling of the light: the table of the nearest-neighbour BTF's luminance over the
// (alpha, beta) cells of the discretization at the query's texel and nearest view sample.
LightDistribution Material::LightDistributionAt(float x, float y, float viewAzimuth, float viewElevation,
                                                Wrap wrap) const {
  return Translate([&] {
    const Model& m = impl_->model;
    LightDistribution d;
    d.viewAzimuth_ = viewAzimuth;
    const float half = std::numbers::pi_v<float> / 2;
    const auto edges = [&](const std::vector<float>& axis) {
      std::vector<float> e(axis.size() + 1);
      e.front() = -half;
      e.back() = half;
      for (std::size_t i = 1; i < axis.size(); ++i) e[i] = std::clamp(0.5f * (axis[i - 1] + axis[i]), -half, half);
      return e;
    };
    d.alphaEdges_ = edges(m.axes[2]);
    d.betaEdges_ = edges(m.axes[3]);
    for (float b : d.betaEdges_) d.sinBetaEdges_.push_back(std::sin(b));
    const std::uint32_t na = m.counts[2], nb = m.counts[3];
    Coords c = MakeCoords(m, x, y, viewAzimuth, viewElevation, 0, 0, BTF_INTERP_NEAREST, WrapMode(wrap));
    std::vector<float> scratch, value(m.channels);
    std::vector<double> weight(std::size_t{na} * nb), luminance(weight.size());
    double total = 0;
    for (std::uint32_t i = 0; i < na; ++i) {
      for (std::uint32_t j = 0; j < nb; ++j) {
        c.d[2] = shared::BtfMakeTaps(i, i, 0.0f);
        c.d[3] = shared::BtfMakeTaps(j, j, 0.0f);
        impl_->EvaluateCoords(c, BTF_INTERP_NEAREST, value.data(), scratch);
        double l = 0;
        for (std::uint32_t k = 0; k < m.channels; ++k) l += double(impl_->luminance[k]) * value[k];
        if (!(l > 0) || !std::isfinite(l)) l = 0;
        const double area =
            (double(d.alphaEdges_[i + 1]) - d.alphaEdges_[i]) * (double(d.sinBetaEdges_[j + 1]) - d.sinBetaEdges_[j]);
        luminance[i * nb + j] = l;
        weight[i * nb + j] = l * area;
        total += l * area;
      }
    }
    d.total_ = total;
    if (!(total > 0) || !std::isfinite(total)) {
      // Black (or broken) at this point: sample the hemisphere uniformly instead.
      total = 0;
      for (std::size_t k = 0; k < weight.size(); ++k) {
        const std::size_t i = k / nb, j = k % nb;
        luminance[k] = 1;
        weight[k] =
            (double(d.alphaEdges_[i + 1]) - d.alphaEdges_[i]) * (double(d.sinBetaEdges_[j + 1]) - d.sinBetaEdges_[j]);
        total += weight[k];
      }
      d.total_ = 0;
    }
    d.cdf_.resize(weight.size());
    d.density_.resize(weight.size());
    double running = 0;
    for (std::size_t k = 0; k < weight.size(); ++k) {
      running += weight[k] / total;
      d.cdf_[k] = running;
      d.density_[k] = static_cast<float>(luminance[k] / total);
    }
    d.cdf_.back() = 1.0;
    return d;
  });
}

namespace {

// Tabulations of one batch by (texel, nearest view sample); dropped whole when full, which bounds
// the memory (a table is ~2 KB for an 11 x 11 grid) while a renderer's coherent lanes still hit.
constexpr std::size_t kMaxCachedDistributions = 8192;

template <typename PerQuery>
void ForEachLightQuery(const Material& material, const Model& m, std::span<const CartesianQuery> queries, Wrap wrap,
                       PerQuery&& perQuery) {
  std::unordered_map<std::uint64_t, LightDistribution> cache;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const CartesianQuery& q = queries[i];
    const float viewAzimuth = shared::BtfVectorAzimuth(q.view[0], q.view[1]);
    const float viewElevation = shared::BtfVectorElevation(q.view[0], q.view[1], q.view[2]);
    const Coords c = MakeCoords(m, q.x, q.y, viewAzimuth, viewElevation, 0, 0, BTF_INTERP_NEAREST, WrapMode(wrap));
    const std::uint64_t key =
        ((std::uint64_t{c.y.i0} * m.width + c.x.i0) * m.counts[0] + c.d[0].i0) * m.counts[1] + c.d[1].i0;
    auto at = cache.find(key);
    if (at == cache.end()) {
      if (cache.size() >= kMaxCachedDistributions) cache.clear();
      at = cache.emplace(key, material.LightDistributionAt(q.x, q.y, viewAzimuth, viewElevation, wrap)).first;
    }
    perQuery(i, at->second, viewAzimuth);
  }
}

}  // namespace

void Material::SampleLights(std::span<const CartesianQuery> queries, std::span<const float> u1,
                            std::span<const float> u2, std::span<LightSample> out, Wrap wrap) const {
  Translate([&] {
    if (u1.size() != queries.size() || u2.size() != queries.size() || out.size() != queries.size()) {
      throw eval::Error(ErrorCode::kInvalidArgument, "SampleLights: u1, u2 and out need one entry per query");
    }
    ForEachLightQuery(*this, impl_->model, queries, wrap, [&](std::size_t i, const LightDistribution& d, float az) {
      out[i] = d.SampleFrom(az, u1[i], u2[i]);
    });
  });
}

void Material::LightPdfs(std::span<const CartesianQuery> queries, std::span<float> out, Wrap wrap) const {
  Translate([&] {
    if (out.size() != queries.size())
      throw eval::Error(ErrorCode::kInvalidArgument, "LightPdfs: out needs one entry per query");
    ForEachLightQuery(*this, impl_->model, queries, wrap, [&](std::size_t i, const LightDistribution& d, float az) {
      out[i] = d.PdfFrom(az, queries[i].light);
    });
  });
}

LightSample LightDistribution::Sample(float u1, float u2) const { return SampleFrom(viewAzimuth_, u1, u2); }

float LightDistribution::Pdf(const float light[3]) const { return PdfFrom(viewAzimuth_, light); }

LightSample LightDistribution::SampleFrom(float viewAzimuth, float u1, float u2) const {
  LightSample s;
  if (cdf_.empty()) return s;
  u1 = std::clamp(u1, 0.0f, std::nextafter(1.0f, 0.0f));
  u2 = std::clamp(u2, 0.0f, 1.0f);
  std::size_t k = std::upper_bound(cdf_.begin(), cdf_.end(), double(u1)) - cdf_.begin();
  // Cells of zero probability are never chosen: skip forward over them.
  while (k + 1 < cdf_.size() && density_[k] == 0.0f) ++k;
  k = std::min(k, cdf_.size() - 1);
  const double lo = k == 0 ? 0.0 : cdf_[k - 1];
  const double span = cdf_[k] - lo;
  const float ua = span > 0 ? static_cast<float>(std::clamp((u1 - lo) / span, 0.0, 1.0)) : 0.5f;
  const std::size_t nb = betaEdges_.size() - 1;
  const std::size_t i = k / nb, j = k % nb;
  const float alpha = alphaEdges_[i] + ua * (alphaEdges_[i + 1] - alphaEdges_[i]);
  // Uniform in sin(beta): the solid angle element is cos(beta) d alpha d beta.
  const float sinBeta = sinBetaEdges_[j] + u2 * (sinBetaEdges_[j + 1] - sinBetaEdges_[j]);
  const float beta = std::asin(std::clamp(sinBeta, -1.0f, 1.0f));
  const shared::BtfDirectionF dir = shared::BtfOnionSlicesToLightF(viewAzimuth, shared::BtfOnionSlicesF{alpha, beta});
  const float len = std::sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
  s.direction[0] = dir.x / len;
  s.direction[1] = dir.y / len;
  s.direction[2] = dir.z / len;
  s.pdf = density_[k];
  return s;
}

float LightDistribution::PdfFrom(float viewAzimuth, const float light[3]) const {
  if (cdf_.empty() || !(light[2] > 0.0f)) return 0.0f;
  const shared::BtfOnionSlicesF o =
      shared::BtfLightToOnionSlicesF(viewAzimuth, shared::BtfDirectionF{light[0], light[1], light[2]});
  const auto cell = [](const std::vector<float>& e, float v) {
    const std::size_t n = e.size() - 1;
    const std::size_t at = std::upper_bound(e.begin() + 1, e.end() - 1, v) - (e.begin() + 1);
    return std::min(at, n - 1);
  };
  const std::size_t nb = betaEdges_.size() - 1;
  return density_[cell(alphaEdges_, o.alpha) * nb + cell(betaEdges_, o.beta)];
}

}  // namespace btf::eval
