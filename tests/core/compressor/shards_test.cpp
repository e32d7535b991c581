// One material in shards (compress/shards.h): --seed-only, --shard i/N and merge against the
// whole run on a synthetic onion: one shard gives the whole run's bytes, N shards are
// deterministic and keep the quality, dedup is exact, and merges of the wrong shards fail clearly.
#include "compress/shards.h"
#include "compress/compressor.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace btf {
namespace {

using compress::ShardConfig;

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

// 10 % Halton seed, then the rest in sequence; the refinement on (it reads the merged codebooks).
std::string Body(const std::string& refine = "all", double threshold = 0.97) {
  return test::BlockHfm10Pipeline(threshold, " index=\"true\"") +
         R"(<Stages><Stage name="seed" texels="10%" order="halton"><Node id="M" orderCache="true"/></Stage>
<Stage name="rest" texels="rest"><Node id="M" orderCache="true"/></Stage></Stages>
<WindowManager><Window size="3"/></WindowManager><CodeBTF><Options refine=")" +
         refine + "\"/></CodeBTF>";
}

// The synthetic onion with every texel varied (fixed seeds: a colour factor of 0.6..1.4 per channel,
// +-2 % per value), so that texels no longer repeat and every shard creates entries of its own, as
// on measured data; rows `period` apart stay equal (shards of `period` rows then create equal rows).
void WriteVariedOnion(const std::string& path, std::uint32_t side, std::uint32_t period = 0) {
  test::SyntheticOnion s = test::WriteSyntheticOnion(path, side, side, kCounts);
  const std::uint64_t perTexel = s.header.ValuesPerTexel();
  for (std::uint32_t y = 0; y < side; ++y) {
    for (std::uint32_t x = 0; x < side; ++x) {
      std::mt19937 random((period ? y % period : y) * 1000 + x);
      std::uniform_real_distribution<float> colour(0.6f, 1.4f), noise(0.98f, 1.02f);
      const float factor[3] = {colour(random), colour(random), colour(random)};
      float* texel = &s.values[(std::uint64_t{y} * side + x) * perTexel];
      for (std::uint64_t v = 0; v < perTexel; ++v) texel[v] *= factor[v % 3] * noise(random);
    }
  }
  format::OnionBtfWriter writer(path, s.header);
  writer.AppendLinear(s.values);
  writer.Commit();
}

compress::CompressorConfig Config(const std::string& in, const std::string& out, const std::string& body = Body()) {
  const std::vector<std::string> args = {in, out};
  return test::ParseCompressorConfig(test::CompressorDocument(body, args), args);
}

compress::CompressionResult CompressCpu(const compress::CompressorConfig& config) {
  compress::CpuBackend cpu;
  return compress::Compress(config, cpu);
}

// Seed (unless `seed` is empty: each shard runs it), N shards, merge into `out`.
compress::CompressionResult Sharded(const test::TempDir& dir, const std::string& in, const std::string& out,
                                    std::uint32_t count, bool useSeed, bool deduplicate = false,
                                    const std::string& body = Body()) {
  const std::string seed = dir.File("seed.stateBTF");
  if (useSeed) {
    compress::CompressorConfig c = Config(in, seed, body);
    c.shard.mode = ShardConfig::Mode::kSeedOnly;
    CompressCpu(c);
  }
  std::vector<std::string> shards;
  for (std::uint32_t i = 0; i < count; ++i) {
    shards.push_back(dir.File(fmt::format("shard{}of{}.stateBTF", i, count)));
    compress::CompressorConfig c = Config(in, shards.back(), body);
    c.shard = {ShardConfig::Mode::kShard, i, count, useSeed ? seed : std::string()};
    CompressCpu(c);
  }
  compress::CpuBackend cpu;
  return compress::Merge(Config(in, out, body), shards, deduplicate, cpu);
}

TEST(Shards, SharesAreContiguousCompleteAndEven) {
  for (std::uint64_t size : {0, 1, 2, 7, 64, 97}) {
    for (std::uint32_t count = 1; count <= 5; ++count) {
      std::uint64_t next = 0;
      for (std::uint32_t i = 0; i < count; ++i) {
        const auto [first, last] = compress::ShareOf(size, i, count);
        EXPECT_EQ(first, next) << size << " " << i << "/" << count;
        EXPECT_LE(last - first, size / count + 1);
        EXPECT_GE(last - first, size / count);
        next = last;
      }
      EXPECT_EQ(next, size);
    }
  }
  EXPECT_EQ(compress::ParseShard("2/3", "--shard"), std::make_pair(2u, 3u));
  for (const char* bad : {"3/3", "0/0", "1", "a/2", "1/2x", "-1/2", "/2"}) {
    EXPECT_THROW(compress::ParseShard(bad, "--shard"), UsageError) << bad;
  }
}

TEST(Shards, OneShardMergesToTheBytesOfTheWholeRun) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  WriteVariedOnion(in, 8);
  CompressCpu(Config(in, dir.File("whole.codeBTF")));
  Sharded(dir, in, dir.File("merged.codeBTF"), 1, true);
  const std::string whole = test::Slurp(dir.File("whole.codeBTF"));
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(test::Slurp(dir.File("merged.codeBTF")), whole);
}

TEST(Shards, ThreeShardsAreDeterministicAndKeepTheQuality) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  WriteVariedOnion(in, 9);
  const compress::CompressionResult whole = CompressCpu(Config(in, dir.File("whole.codeBTF")));
  const compress::CompressionResult merged = Sharded(dir, in, dir.File("a.codeBTF"), 3, true);
  const std::string a = test::Slurp(dir.File("a.codeBTF"));
  // Each shard computing the seed itself gives the same shards and file: the seed is deterministic.
  const std::string shard1 = test::Slurp(dir.File("shard1of3.stateBTF"));
  Sharded(dir, in, dir.File("b.codeBTF"), 3, false);
  EXPECT_EQ(test::Slurp(dir.File("shard1of3.stateBTF")), shard1);
  EXPECT_EQ(test::Slurp(dir.File("b.codeBTF")), a);
  EXPECT_NE(a, test::Slurp(dir.File("whole.codeBTF")));  // three shards really compressed apart
  // Every texel decodes from its shard's entries; the shards only add rows, so quality stays:
  // within 1 % of the whole run's mean SSIM and 5 % of its relative RMSE (8-bit quantized).
  EXPECT_NEAR(merged.meanSsim, whole.meanSsim, 0.01 * whole.meanSsim);
  EXPECT_LT(merged.relativeRmse, 1.05 * whole.relativeRmse);
  EXPECT_GE(merged.codeBtfBytes, whole.codeBtfBytes);
}

TEST(Shards, DeduplicationIsExactAndSmaller) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  // Without the refinement, joining equal rows must not change one decoded value.
  const std::string body = Body("off");
  WriteVariedOnion(in, 9, 3);  // three shards of three rows each see the same texels
  const auto plain = Sharded(dir, in, dir.File("plain.codeBTF"), 3, true, false, body);
  const auto joined = Sharded(dir, in, dir.File("joined.codeBTF"), 3, true, true, body);
  EXPECT_LT(joined.codeBtfBytes, plain.codeBtfBytes);
  const format::CodeBtf a = format::ReadCodeBtf(dir.File("plain.codeBTF")),
                        b = format::ReadCodeBtf(dir.File("joined.codeBTF"));
  mlvq::TexelDecoder da(a, "plain"), db(b, "joined");
  std::vector<float> va(da.ValuesPerTexel()), vb(db.ValuesPerTexel());
  for (std::uint32_t y = 0; y < 9; ++y) {
    for (std::uint32_t x = 0; x < 9; ++x) {
      da.DecodeTexel(x, y, va);
      db.DecodeTexel(x, y, vb);
      ASSERT_EQ(va, vb) << "texel " << x << "," << y;
    }
  }
}

// Merges of the wrong files fail before writing, naming the file and the field.
TEST(Shards, MergeRefusesMissingRepeatedOrForeignShards) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  WriteVariedOnion(in, 8);
  Sharded(dir, in, dir.File("ok.codeBTF"), 3, true);
  const std::string s0 = dir.File("shard0of3.stateBTF"), s1 = dir.File("shard1of3.stateBTF"),
                    s2 = dir.File("shard2of3.stateBTF");
  const auto expectFailure = [&](const std::vector<std::string>& shards, const std::string& field,
                                 const std::string& body = Body()) {
    compress::CpuBackend cpu;
    const std::string out = dir.File("bad.codeBTF");
    try {
      compress::Merge(Config(in, out, body), shards, false, cpu);
      ADD_FAILURE() << "merged " << shards.size() << " shards";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(out));
  };
  expectFailure({s0, s1}, "shard count");
  expectFailure({s0, s1, s1}, "shard index");
  expectFailure({dir.File("seed.stateBTF")}, "not a shard");
  expectFailure({s0, s1, s2}, "fingerprint", Body("all", 0.9));  // another threshold than the shards'
  // A shard of another seed (another input) among the right ones.
  const std::string other = dir.File("other.onionBTF");
  test::WriteSyntheticOnion(other, 8, 8, kCounts, 3, false, 7, 9);
  compress::CompressorConfig c = Config(other, dir.File("foreign.stateBTF"));
  c.shard = {ShardConfig::Mode::kShard, 2, 3, ""};
  CompressCpu(c);
  expectFailure({s0, s1, dir.File("foreign.stateBTF")}, "fingerprint");
}

TEST(Shards, TheExecutableSeedsShardsAndMerges) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 8, 8, kCounts);
  const std::string config = dir.File("c.xml");
  std::ofstream(config) << "<BTFCut version=\"1.0\"><Compressor><OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>"
                        << "<Compute backend=\"cpu\"/>" << Body() << "</Compressor></BTFCut>";
  const auto run = [&](const std::string& args) {
    return test::RunTool("compressor", args + " --quiet", dir.Path().string());
  };
  ASSERT_EQ(run(fmt::format("{} {} {}", config, in, dir.File("whole.codeBTF"))).exitCode, 0);
  ASSERT_EQ(run(fmt::format("{} {} {} --seed-only", config, in, dir.File("seed.stateBTF"))).exitCode, 0);
  std::string shards;
  for (int i = 0; i < 2; ++i) {
    const std::string shard = dir.File(fmt::format("s{}.stateBTF", i));
    const auto r = run(fmt::format("{} {} {} --shard {}/2 --seed {}", config, in, shard, i, dir.File("seed.stateBTF")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    shards += " " + shard;
  }
  // The merge finds the input through the shards; --deduplicate is accepted.
  const auto merged = run(fmt::format("merge {}{} {} --deduplicate --report {}", config, shards, dir.File("m.codeBTF"),
                                      dir.File("m.json")));
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  EXPECT_NE(test::Slurp(dir.File("m.json")).find("\"rows_joined\""), std::string::npos);
  EXPECT_GT(format::ReadCodeBtf(dir.File("m.codeBTF")).codebooks.size(), 0u);
  // Usage errors exit 2 and say what was expected.
  const auto bad = run(fmt::format("{} {} {} --shard 2/2", config, in, dir.File("x.stateBTF")));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("0 <= i < N"), std::string::npos) << bad.err;
  EXPECT_EQ(
      run(fmt::format("{} {} {} --seed {}", config, in, dir.File("x.stateBTF"), dir.File("seed.stateBTF"))).exitCode,
      2);
  // A shard cannot start from a state that is not a seed.
  const auto notSeed =
      run(fmt::format("{} {} {} --shard 0/2 --seed {}", config, in, dir.File("x.stateBTF"), dir.File("s1.stateBTF")));
  EXPECT_EQ(notSeed.exitCode, 1);
  EXPECT_NE(notSeed.err.find("s1.stateBTF"), std::string::npos) << notSeed.err;
}

}  // namespace
}  // namespace btf
