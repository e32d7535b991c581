// Compression of the synthetic inputs through btfcut::compressor (tests only: the Evaluator
// itself never links it), and query generation.
#include "fixtures.h"

#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "compress/backend.h"
#include "compress/compressor.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>

namespace btf::test {

namespace {

std::string ProcessFolder() {
  const char* base = std::getenv("BTFCUT_TEMP_DIR");
  const auto folder = std::filesystem::path(base ? base : "/tmp") / "tests" / fmt::format("evaluator-{}", ::getpid());
  std::filesystem::create_directories(folder);
  return folder.string();
}

}  // namespace

const Compressed& CompressedFile(const std::string& key, const std::string& pipeline, std::uint32_t size,
                                 std::uint32_t channels, bool hdr, const std::string& extraBody) {
  static std::map<std::string, std::unique_ptr<Compressed>> cache;
  auto& slot = cache[key];
  if (slot) return *slot;
  auto c = std::make_unique<Compressed>();
  const std::string folder = ProcessFolder();
  c->onionPath = folder + "/" + key + ".onionBTF";
  c->codePath = folder + "/" + key + ".codeBTF";
  const std::vector<std::string> args = {c->onionPath, c->codePath};
  c->onion = WriteSyntheticOnion(args[0], size, size, kEvalCounts, channels, hdr);
  const std::string body = pipeline +
                           "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window "
                           "size=\"3\"/></WindowManager>" +
                           extraBody;
  const auto doc = CompressorDocument(body, args);
  const compress::CompressorConfig config = ParseCompressorConfig(doc, args);
  compress::CpuBackend cpu;
  compress::Compress(config, cpu);
  slot = std::move(c);
  return *slot;
}

eval::Query SampleQuery(const format::CodeBtf& code, std::uint32_t tx, std::uint32_t ty, std::uint32_t a,
                        std::uint32_t e, std::uint32_t al, std::uint32_t b) {
  const auto& d = code.discretization;
  const geometry::Spherical light =
      geometry::OnionSlicesToSpherical(d.viewAzimuths[a], geometry::OnionSlices{d.alphas[al], d.betas[b]});
  eval::Query q;
  q.x = (tx + 0.5f) / code.material.width;
  q.y = (ty + 0.5f) / code.material.height;
  q.viewAzimuth = static_cast<float>(d.viewAzimuths[a]);
  q.viewElevation = static_cast<float>(d.viewElevations[e]);
  q.lightAzimuth = static_cast<float>(light.azimuth);
  q.lightElevation = static_cast<float>(light.elevation);
  return q;
}

void ExpectPathsAgree(eval::Material& m, const std::vector<eval::Query>& q, eval::Interpolation mode, eval::Wrap wrap,
                      bool cartesian) {
  std::vector<float> cl(q.size() * m.Channels()), cpu(cl.size());
  const eval::EvalSettings s{mode, wrap};
  if (cartesian) {
    const auto c = ToCartesian(q);
    m.Evaluate(c, cl, s);
    m.EvaluateCpu(c, cpu, s);
  } else {
    m.Evaluate(q, cl, s);
    m.EvaluateCpu(q, cpu, s);
  }
  // Tolerance 1e-5 + 1e-4 x the pixel's largest channel, not the value's own: the inverse colour
  // transforms (YCbCr, LogLuv -> XYZ -> RGB) mix the channels with coefficients of order 1, so a
  // small channel next to a large one carries the large one's float rounding (cancellation; an HDR
  // pixel of R 57 and B 0.0275 differed by 1.6e-5 in B between the two paths).
  const std::uint32_t channels = m.Channels();
  std::size_t violations = 0;
  double worst = 0;
  for (std::size_t p = 0; p < q.size(); ++p) {
    double scale = 0;
    for (std::uint32_t c = 0; c < channels; ++c) scale = std::max(scale, std::abs(double{cpu[p * channels + c]}));
    for (std::uint32_t c = 0; c < channels; ++c) {
      const double error = std::abs(double{cl[p * channels + c]} - cpu[p * channels + c]);
      const bool finite = std::isfinite(cl[p * channels + c]) && std::isfinite(cpu[p * channels + c]);
      if (!finite || error > 1e-5 + 1e-4 * scale) ++violations;
      if (scale > 0) worst = std::max(worst, error / scale);
    }
  }
  const std::size_t allowed = mode == eval::Interpolation::kNearest ? cl.size() / 1000 : 0;
  EXPECT_LE(violations, allowed) << "mode " << int(mode) << " wrap " << int(wrap) << " cartesian " << cartesian
                                 << " worst error relative to the pixel " << worst;
}

void ExpectQueriesPerWorkItemGiveTheSameBits(const std::string& path) {
  const auto load = [&](unsigned perItem) {
    eval::Options o;
    o.backend = eval::Backend::kOpenCL;
    o.openclQueriesPerWorkItem = perItem;
    return eval::Material::Load(path, o);
  };
  eval::Material one = load(1), many = load(eval::kCpuQueriesPerWorkItem);
  ASSERT_EQ(many.OpenClQueriesPerWorkItem(), eval::kCpuQueriesPerWorkItem);
  // The number of values whose bits differ, and the first of them in the message.
  const auto expectSameBits = [](const std::vector<float>& other, const std::vector<float>& reference,
                                 const std::string& what) {
    ASSERT_EQ(other.size(), reference.size());
    std::size_t differ = 0, first = 0;
    for (std::size_t i = 0; i < other.size(); ++i) {
      if (std::memcmp(&other[i], &reference[i], sizeof(float)) != 0 && differ++ == 0) first = i;
    }
    EXPECT_EQ(differ, 0u) << what << ": first at value " << first << " (" << other[first] << " against "
                          << reference[first] << ")";
  };
  const std::uint32_t channels = one.Channels();
  std::vector<eval::Query> queries = RandomQueries(1000, 21, 3.0f);  // inside and outside [0, 1)
  const std::uint32_t w = 37, h = 5;                                 // rows of 37 pixels
  std::vector<float> a, b;
  for (std::size_t i = 0; i < std::size_t{w} * h; ++i) {
    const auto& e = queries[i];
    a.insert(a.end(), {e.x, e.y, e.viewAzimuth, e.viewElevation});
    b.insert(b.end(), {e.lightAzimuth, e.lightElevation, 0.0f, 0.0f});
  }
  for (const auto mode :
       {eval::Interpolation::kNearest, eval::Interpolation::kAngular4D, eval::Interpolation::kFull6D}) {
    for (const std::size_t count : {std::size_t{3}, queries.size()}) {
      const std::vector<eval::Query> q(queries.begin(), queries.begin() + static_cast<std::ptrdiff_t>(count));
      const auto cartesian = ToCartesian(q);
      for (const auto wrap : {eval::Wrap::kTile, eval::Wrap::kClamp}) {
        const eval::EvalSettings s{mode, wrap};
        std::vector<float> reference(count * channels), other(reference.size());
        one.Evaluate(q, reference, s);
        many.Evaluate(q, other, s);
        expectSameBits(other, reference, fmt::format("spherical, mode {}, {} queries", int(mode), count));
        one.Evaluate(cartesian, reference, s);
        many.Evaluate(cartesian, other, s);
        expectSameBits(other, reference, fmt::format("Cartesian, mode {}, {} queries", int(mode), count));
      }
    }
    if (channels <= 4) {
      std::vector<float> reference(std::size_t{w} * h * 4), other(reference.size());
      one.EvaluateImage(w, h, a, b, reference, {mode, eval::Wrap::kTile});
      many.EvaluateImage(w, h, a, b, other, {mode, eval::Wrap::kTile});
      expectSameBits(other, reference, fmt::format("image, mode {}", int(mode)));
    }
  }
}

std::string SplitLayoutPipeline(int splits) {
  // Levels above the separation split thetaV, phiV, alpha in turn (scaled); below it both
  // branches split the remaining dimensions and store the rest.
  const char* dims[] = {"T", "P", "A"};
  std::string nodes;
  std::string parentChild = splits == 0 ? "YCC" : "S0";
  for (int k = 0; k < splits; ++k) {
    const std::string child = k + 1 < splits ? fmt::format("S{}", k + 1) : "YCC";
    nodes += fmt::format(
        "<Node id=\"S{}\" type=\"FindOrSplit\" compare=\"ssimScaling\" child=\"{}\" threshold=\"0.95\"/>", k, child);
  }
  (void)dims;
  nodes += "<Node id=\"YCC\" type=\"Transform\" transform=\"auto\" child=\"LC\"/>";
  nodes +=
      "<Node id=\"LC\" type=\"SplitChannels\"><Output channels=\"1\" target=\"L0\"/><Output channels=\"2\" "
      "target=\"C0\"/></Node>";
  for (const char* branch : {"L", "C"}) {
    for (int k = splits; k < 3; ++k) {
      const std::string child = fmt::format("{}{}", branch, k - splits + 1);
      nodes += fmt::format("<Node id=\"{}{}\" type=\"FindOrSplit\" compare=\"ssim\" child=\"{}\" threshold=\"0.95\"/>",
                           branch, k - splits, child);
    }
    nodes += fmt::format("<Node id=\"{}{}\" type=\"FindOrSave\" compare=\"{}\" threshold=\"0.95\"/>", branch,
                         3 - splits, branch[0] == 'L' ? "ssimScaling" : "ssim");
  }
  return fmt::format(
      "<Pipeline root=\"{}\"><CompareUnit id=\"ssim\" type=\"SSIM\"/>"
      "<CompareUnit id=\"ssimScaling\" type=\"SSIMScaling\"/>{}</Pipeline>",
      parentChild, nodes);
}

void ExpectBatchedPathEqualsReference(const std::string& path, std::size_t count, std::uint32_t seed) {
  const std::vector<eval::Query> spherical = RandomQueries(count, seed, 2.0f);
  ExpectBatchedPathEqualsReference(path, spherical, ToCartesian(spherical));
}

void ExpectBatchedPathEqualsReference(const std::string& path, const std::vector<eval::Query>& spherical,
                                      const std::vector<eval::CartesianQuery>& cartesian) {
  eval::Options fast;
  fast.backend = eval::Backend::kCpu;
  fast.cpuThreads = 2;
  eval::Options reference = fast;
  reference.cpuReferencePath = true;
  reference.cpuThreads = 1;
  const eval::Material batched = eval::Material::Load(path, fast), one = eval::Material::Load(path, reference);
  for (auto mode : {eval::Interpolation::kNearest, eval::Interpolation::kAngular4D, eval::Interpolation::kFull6D}) {
    for (auto wrap : {eval::Wrap::kTile, eval::Wrap::kClamp}) {
      for (bool isCartesian : {false, true}) {
        SCOPED_TRACE(fmt::format("mode {}, wrap {}, {}", static_cast<int>(mode), static_cast<int>(wrap),
                                 isCartesian ? "Cartesian" : "spherical"));
        const std::size_t values = (isCartesian ? cartesian.size() : spherical.size()) * batched.Channels();
        std::vector<float> a(values), b(values);
        if (isCartesian) {
          batched.EvaluateCpu(cartesian, a, {mode, wrap});
          one.EvaluateCpu(cartesian, b, {mode, wrap});
        } else {
          batched.EvaluateCpu(spherical, a, {mode, wrap});
          one.EvaluateCpu(spherical, b, {mode, wrap});
        }
        std::size_t differ = 0, first = values, nan = 0;
        for (std::size_t i = 0; i < values; ++i) {
          if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) {
            ++differ;
            first = std::min(first, i);
          }
          if (std::isnan(a[i])) ++nan;
        }
        EXPECT_EQ(differ, 0u) << "first at value " << first << ": " << (first < values ? a[first] : 0.0f) << " vs "
                              << (first < values ? b[first] : 0.0f);
        EXPECT_EQ(nan, 0u);
      }
    }
  }
}

std::uint64_t ExpectPointDecoderEqualsTexelDecoder(const std::string& path) {
  const format::CodeBtf code = format::SelectMaterial(format::ReadCodeBtf(path), 0);
  const std::vector<mlvq::Codebook> books = format::UnpackCodebooks(path, code);
  std::uint32_t counts[mlvq::kDimensions];
  code.Counts(counts);
  mlvq::TexelDecoder texels(code, path);
  const mlvq::PointDecoder points(code.pipeline, books, counts, code.material.width);
  const std::uint32_t channels = code.material.Channels();
  std::vector<float> texel(texels.ValuesPerTexel()), value(channels), scratch(points.ScratchSize());
  // Zero weights make every lerp a + 0 (b - a) = a and every other corner's share 0 exactly, so
  // the interpolating modes must give the sample itself too: no tolerance.
  const auto tap = [](std::uint32_t i) { return shared::BtfMakeTaps(i, i, 0.0f); };
  std::uint64_t compared = 0, differ = 0;
  for (std::uint32_t ty = 0; ty < code.material.height; ++ty) {
    for (std::uint32_t tx = 0; tx < code.material.width; ++tx) {
      texels.DecodeTexel(tx, ty, texel);
      mlvq::QueryTaps q;
      q.x = tap(tx);
      q.y = tap(ty);
      std::uint64_t sample = 0;
      for (std::uint32_t a = 0; a < counts[0]; ++a)
        for (std::uint32_t e = 0; e < counts[1]; ++e)
          for (std::uint32_t al = 0; al < counts[2]; ++al)
            for (std::uint32_t b = 0; b < counts[3]; ++b, ++sample) {
              q.d[0] = tap(a);
              q.d[1] = tap(e);
              q.d[2] = tap(al);
              q.d[3] = tap(b);
              for (int mode : {BTF_INTERP_NEAREST, BTF_INTERP_ANGULAR, BTF_INTERP_FULL}) {
                points.Evaluate(q, mode, value.data(), scratch.data());
                for (std::uint32_t c = 0; c < channels; ++c, ++compared) {
                  if (value[c] != texel[sample * channels + c] && differ++ == 0) {
                    ADD_FAILURE() << path << ": texel (" << tx << ", " << ty << ") sample " << sample << " channel "
                                  << c << " mode " << mode << ": " << value[c] << " vs "
                                  << texel[sample * channels + c];
                  }
                }
              }
            }
    }
  }
  EXPECT_EQ(differ, 0u) << "of " << compared;
  return compared;
}

std::vector<eval::Query> RandomQueries(std::size_t n, std::uint32_t seed, float spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<eval::Query> q(n);
  for (auto& e : q) {
    // spread > 1 leaves the domain: tiling/clamping of x, y, wrapping of azimuths, clamped
    // elevations up to below the horizon.
    e = {spread * (2 * u(rng) - 1), spread * (2 * u(rng) - 1),
         spread * 2 * pi * u(rng),  std::min(spread, 1.1f) * pi / 2 * u(rng),
         spread * 2 * pi * u(rng),  std::min(spread, 1.1f) * pi / 2 * u(rng)};
    if (spread <= 1.0f) {
      e.x = u(rng);
      e.y = u(rng);
    }
  }
  return q;
}

std::vector<eval::CartesianQuery> ToCartesian(const std::vector<eval::Query>& q) {
  std::vector<eval::CartesianQuery> out(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto dir = [](float azimuth, float elevation, float* v) {
      v[0] = std::cos(azimuth) * std::sin(elevation);
      v[1] = std::sin(azimuth) * std::sin(elevation);
      v[2] = std::cos(elevation);
    };
    out[i].x = q[i].x;
    out[i].y = q[i].y;
    dir(q[i].viewAzimuth, q[i].viewElevation, out[i].view);
    dir(q[i].lightAzimuth, q[i].lightElevation, out[i].light);
  }
  return out;
}

Comparison Compare(const std::vector<float>& a, const std::vector<float>& b, double absolute, double relative) {
  Comparison c;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const double d = std::abs(double(a[i]) - double(b[i]));
    if (!(d <= absolute + relative * std::abs(double(b[i])))) ++c.violations;
    c.worst = std::max(c.worst, d / std::max(1e-6, std::abs(double(b[i]))));
  }
  if (a.size() != b.size()) c.violations += 1;
  return c;
}

}  // namespace btf::test
