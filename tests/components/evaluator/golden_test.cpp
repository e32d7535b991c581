// Frozen codeBTF files (golden/, written once by Golden.Regenerate) must keep decoding to their
// recorded values; every truncated prefix and corrupted copy must fail cleanly, also via the C API.
#include "fixtures.h"

#include "btfcut/evaluator.h"
#include "btfcut/evaluator_c.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/code_btf_writer.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace btf {
namespace {

const std::string kGoldenDir = BTFCUT_EVALUATOR_GOLDEN_DIR;
const char* const kGoldenNames[] = {"ldr_hfm10", "hdr_hfm10"};

std::vector<char> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const std::string& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
}

struct Expected {
  eval::Interpolation mode;
  eval::Wrap wrap;
  eval::Query query;
  std::vector<float> values;
};

// One line per query: mode wrap x y viewAzimuth viewElevation lightAzimuth lightElevation values...
std::vector<Expected> ReadExpected(const std::string& path, std::uint32_t channels) {
  std::ifstream in(path);
  std::vector<Expected> all;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    int mode = 0, wrap = 0;
    Expected e;
    s >> mode >> wrap >> e.query.x >> e.query.y >> e.query.viewAzimuth >> e.query.viewElevation >>
        e.query.lightAzimuth >> e.query.lightElevation;
    e.mode = static_cast<eval::Interpolation>(mode);
    e.wrap = static_cast<eval::Wrap>(wrap);
    e.values.resize(channels);
    for (auto& v : e.values) s >> v;
    if (!s) throw std::runtime_error(path + ": bad line: " + line);
    all.push_back(e);
  }
  return all;
}

eval::Material LoadCpu(const std::string& path) {
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  return eval::Material::Load(path, o);
}

// Writes golden/<name>.codeBTF and <name>.expected. Run once, on purpose only:
//   BTFCUT_REGENERATE_GOLDEN=1 build/tests/test_evaluator --gtest_filter=Golden.Regenerate
// BTFCUT_REGENERATE_GOLDEN=expected keeps the frozen codeBTFs and rewrites only what the Evaluator
// decodes them to (an intended change of the decoding: say which in the commit).
TEST(Golden, Regenerate) {
  if (!std::getenv("BTFCUT_REGENERATE_GOLDEN")) GTEST_SKIP() << "set BTFCUT_REGENERATE_GOLDEN=1 to rewrite golden/";
  const test::Compressed* files[] = {
      &test::CompressedFile("golden_ldr", test::Hfm10Pipeline(0.95), 4),
      &test::CompressedFile("golden_hdr", test::Hfm10Pipeline(0.95, 1.0 / 256), 4, 3, true)};
  for (int f = 0; f < 2; ++f) {
    const std::string target = kGoldenDir + "/" + kGoldenNames[f];
    if (std::string(std::getenv("BTFCUT_REGENERATE_GOLDEN")) != "expected") {
      std::filesystem::copy_file(files[f]->codePath, target + ".codeBTF",
                                 std::filesystem::copy_options::overwrite_existing);
    }
    eval::Material m = LoadCpu(target + ".codeBTF");
    std::ofstream out(target + ".expected");
    out << "# mode wrap x y viewAzimuth viewElevation lightAzimuth lightElevation values (C++ path)\n";
    const auto queries = test::RandomQueries(24, 100 + f, 1.5f);
    for (int mode = 0; mode < 3; ++mode) {
      for (int wrap = 0; wrap < 2; ++wrap) {
        std::vector<float> v(queries.size() * m.Channels());
        m.EvaluateCpu(queries, v, {static_cast<eval::Interpolation>(mode), static_cast<eval::Wrap>(wrap)});
        for (std::size_t i = 0; i < queries.size(); ++i) {
          const auto& q = queries[i];
          char buffer[512];
          std::snprintf(buffer, sizeof buffer, "%d %d %.9g %.9g %.9g %.9g %.9g %.9g", mode, wrap, q.x, q.y,
                        q.viewAzimuth, q.viewElevation, q.lightAzimuth, q.lightElevation);
          out << buffer;
          for (std::uint32_t c = 0; c < m.Channels(); ++c) {
            std::snprintf(buffer, sizeof buffer, " %.9g", v[i * m.Channels() + c]);
            out << buffer;
          }
          out << "\n";
        }
      }
    }
  }
}

TEST(Golden, FrozenFilesKeepDecodingToTheirValues) {
  for (const char* name : kGoldenNames) {
    SCOPED_TRACE(name);
    const std::string path = kGoldenDir + "/" + name + ".codeBTF";
    eval::Material cpu = LoadCpu(path);
    eval::Options o;
    o.backend = eval::Backend::kAuto;
    eval::Material cl = eval::Material::Load(path, o);
    const auto expected = ReadExpected(kGoldenDir + "/" + name + ".expected", cpu.Channels());
    ASSERT_EQ(expected.size(), 24u * 6u);
    for (const auto& e : expected) {
      std::vector<float> v(cpu.Channels());
      cpu.EvaluateCpu(std::span<const eval::Query>(&e.query, 1), v, {e.mode, e.wrap});
      // The C++ path: the recorded values to float rounding (printed with 9 digits).
      const auto c = test::Compare(v, e.values, 1e-7, 1e-6);
      EXPECT_EQ(c.violations, 0u) << "mode " << int(e.mode) << " worst " << c.worst;
      if (cl.UsesOpenCL() && e.mode == eval::Interpolation::kAngular4D) {
        cl.Evaluate(std::span<const eval::Query>(&e.query, 1), v, {e.mode, e.wrap});
        const auto d = test::Compare(v, e.values, 1e-5, 1e-4);  // the OpenCL tolerance
        EXPECT_EQ(d.violations, 0u) << "OpenCL worst " << d.worst;
      }
    }
  }
}

void ExpectCleanFailure(const std::string& path, const std::string& what) {
  try {
    LoadCpu(path);
    ADD_FAILURE() << what << " was accepted";
  } catch (const eval::Error& e) {
    EXPECT_TRUE(e.Code() == eval::ErrorCode::kData || e.Code() == eval::ErrorCode::kIo) << what << ": " << e.what();
    EXPECT_NE(std::string(e.what()), "") << what;
  }
  btfcut_material* handle = nullptr;
  const btfcut_status status = btfcut_open(path.c_str(), BTFCUT_BACKEND_CPU, &handle);
  EXPECT_TRUE(status == BTFCUT_ERROR_DATA || status == BTFCUT_ERROR_IO) << what << ": " << status;
  EXPECT_EQ(handle, nullptr);
  EXPECT_NE(std::string(btfcut_last_error()), "") << what;
  btfcut_close(handle);
}

TEST(Golden, EveryTruncatedPrefixFailsCleanly) {
  test::TempDir dir;
  const std::vector<char> bytes = ReadBytes(kGoldenDir + "/ldr_hfm10.codeBTF");
  ASSERT_GT(bytes.size(), 100u);
  const std::string path = dir.File("cut.codeBTF");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    WriteBytes(path, bytes.data(), n);
    ExpectCleanFailure(path, "prefix of " + std::to_string(n) + " bytes");
    if (HasFailure()) break;
  }
}

TEST(Golden, EveryFlippedByteFailsCleanly) {
  test::TempDir dir;
  std::vector<char> bytes = ReadBytes(kGoldenDir + "/ldr_hfm10.codeBTF");
  const std::string path = dir.File("flipped.codeBTF");
  // Every byte is under a checksum or checked by value, so every flip must be refused.
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);
    WriteBytes(path, bytes.data(), bytes.size());
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);
    ExpectCleanFailure(path, "flip at byte " + std::to_string(i));
    if (HasFailure()) break;
  }
}

TEST(Golden, CorruptionsWithValidChecksumsFailCleanly) {
  test::TempDir dir;
  const std::string source = kGoldenDir + "/ldr_hfm10.codeBTF";
  int rejectedByWriter = 0, tried = 0;
  const auto attempt = [&](const std::string& what, auto&& change) {
    format::CodeBtf code = format::ReadCodeBtf(source);
    change(code);
    const std::string path = dir.File("c" + std::to_string(tried++) + ".codeBTF");
    try {
      format::WriteCodeBtf(path, code);
    } catch (const std::exception&) {
      ++rejectedByWriter;  // the writer refuses it: cannot exist on disk through us
      return;
    }
    ExpectCleanFailure(path, what);
  };
  attempt("float-collapsing betas",
          [](format::CodeBtf& c) { c.discretization.betas[1] = c.discretization.betas[0] + 1e-12; });
  attempt("azimuths over two periods", [](format::CodeBtf& c) { c.discretization.viewAzimuths.back() = 13.0; });
  attempt("a huge width", [](format::CodeBtf& c) { c.material.width = 65536; });
  attempt("indices past their codebook", [](format::CodeBtf& c) {
    for (auto& s : c.codebooks)
      for (auto& g : s.codebook.groups)
        if (g.coding == mlvq::GroupCoding::kMinBits) g.minInt = 0x40000000u;
  });
  attempt("a NaN scale range", [](format::CodeBtf& c) {
    for (auto& s : c.codebooks)
      for (auto& g : s.codebook.groups)
        if (g.coding == mlvq::GroupCoding::kQuantized) g.maximum = std::nanf("");
  });
  attempt("a dangling child", [](format::CodeBtf& c) { c.pipeline.nodes[1].children[0] = 999; });
  std::printf("%d of %d corruptions were refused by the writer already\n", rejectedByWriter, tried);
}

}  // namespace
}  // namespace btf
