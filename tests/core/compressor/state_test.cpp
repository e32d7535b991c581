// stateBTF (6.3.9.1): the format's round trip and its truncation/corruption loops, and resumes
// that must give the codeBTF of an uninterrupted run byte for byte: stopped in-process after N
// texels (every stage, stage boundaries included) and a real compressor process killed mid-run.
#include "btfcut/formats/state_btf.h"

#include "btfcut/errors.h"
#include "compress/compressor.h"
#include "compress/pipeline.h"
#include "support/corrupted_copies.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

std::string Bytes(const std::string& path) { return test::Slurp(path); }

// Three stages exercising every order, strict and relaxed thresholds, locking and the
// comparison-order cache (its order decides later matches, so the snapshot must hold it).
std::string StagedBody(const std::string& state, std::uint64_t interval = 1,
                       const std::string& pipeline = test::Hfm10Pipeline(0.97)) {
  return pipeline + R"(<Stages>
  <Stage name="strict" texels="10%" order="halton"><Node id="M" threshold="0.99"/></Stage>
  <Stage name="random" texels="20" order="random" seed="5"><Node id="P3" orderCache="true"/><Node id="I1" orderCache="true"/></Stage>
  <Stage name="locked" texels="rest" order="sequential" lock="true"><Node id="I1" lock="false"/></Stage>
</Stages><WindowManager><Window size="3"/></WindowManager>)" +
         (state.empty() ? std::string()
                        : fmt::format("<StateBTF target=\"{}\" texels=\"{}\" seconds=\"0\"/>", state, interval));
}

using Stop = test::StopRun;

// Compresses `in` into `out`; a non-zero `stopAfter` stops (as a kill would) after that many
// texels, when the snapshot of the last one is already written.
void CompressRun(const std::string& in, const std::string& out, const std::string& state, const std::string& resume,
                 std::uint64_t stopAfter, const std::string& pipeline = test::Hfm10Pipeline(0.97)) {
  const std::vector<std::string> args = {in, out};
  // A run that will stop snapshots after every texel, so its last snapshot is exactly at the
  // stop; a run to the end snapshots rarely (each snapshot is an fsync).
  const auto doc = test::CompressorDocument(StagedBody(state, stopAfter ? 1 : 1000, pipeline), args);
  compress::CompressorConfig config = test::ParseCompressorConfig(doc, args);
  config.state.resume = resume;
  test::CompressStoppingAfter(config, stopAfter);
}

TEST(StateBtf, RoundTripAndEveryTruncationOrCorruptionFails) {
  test::TempDir dir;
  format::StateBtf state;
  state.fingerprint = "input x\nstage y\n";
  state.stage = 1;
  state.stageTexels = 7;
  state.texelsDone = 12;
  state.nodes = {{2, {1, 2, 3, 4}, {1, 0}}, {0, {}, {}}, {3, {9, 8, 7}, {}}};
  state.shard = {1, 3, "/data/in.onionBTF", {2, 0, 1}};  // version 3: a shard's record
  const std::string path = dir.File("s.stateBTF");
  format::WriteStateBtf(path, state);
  EXPECT_EQ(format::ReadStateBtf(path), state);
  const std::string bytes = Bytes(path);
  EXPECT_EQ(bytes.substr(0, 8), "BTFCUTSB");
  test::ExpectEveryTruncationAndFlipFails(bytes, dir.File("bad.stateBTF"),
                                          [](const std::string& bad) { format::ReadStateBtf(bad); });
}

TEST(StateBtf, ResumingAfterAnyTexelGivesTheSameCodeBtf) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 10, 10, kCounts);
  CompressRun(in, dir.File("whole.codeBTF"), "", "", 0);
  const std::string whole = Bytes(dir.File("whole.codeBTF"));
  ASSERT_FALSE(whole.empty());
  // 10 texels in the strict stage, 20 random, 70 locked: stop inside each, and at both seams.
  for (std::uint64_t stopAfter : {1, 6, 10, 11, 29, 30, 31, 77, 99}) {
    const std::string state = dir.File(fmt::format("s{}.stateBTF", stopAfter));
    const std::string out = dir.File(fmt::format("r{}.codeBTF", stopAfter));
    EXPECT_THROW(CompressRun(in, out, state, "", stopAfter), Stop);
    ASSERT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(format::ReadStateBtf(state).texelsDone, stopAfter);
    CompressRun(in, out, state, state, 0);
    EXPECT_EQ(Bytes(out), whole) << "stopped after " << stopAfter << " texels";
  }
  // A resume of a resume: stop again later, continue from the newer snapshot.
  const std::string state = dir.File("twice.stateBTF");
  EXPECT_THROW(CompressRun(in, dir.File("twice.codeBTF"), state, "", 15), Stop);
  EXPECT_THROW(CompressRun(in, dir.File("twice.codeBTF"), state, state, 40), Stop);
  EXPECT_EQ(format::ReadStateBtf(state).texelsDone, 55u);
  CompressRun(in, dir.File("twice.codeBTF"), state, state, 0);
  EXPECT_EQ(Bytes(dir.File("twice.codeBTF")), whole);
}

TEST(StateBtf, ResumingWithTheCandidateIndexGivesTheSameCodeBtf) {
  // The index is rebuilt from the snapshot's rows at once; the run it continues grew it texel by
  // texel. Few candidates, so that the index (not the codebook size) decides the matches.
  const std::string pipeline = test::BlockHfm10Pipeline(0.97, " index=\"true\" candidates=\"2\"");
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 10, 10, kCounts);
  CompressRun(in, dir.File("whole.codeBTF"), "", "", 0, pipeline);
  const std::string whole = Bytes(dir.File("whole.codeBTF"));
  ASSERT_FALSE(whole.empty());
  for (std::uint64_t stopAfter : {3, 10, 31, 64}) {
    const std::string state = dir.File(fmt::format("s{}.stateBTF", stopAfter));
    const std::string out = dir.File(fmt::format("r{}.codeBTF", stopAfter));
    EXPECT_THROW(CompressRun(in, out, state, "", stopAfter, pipeline), Stop);
    CompressRun(in, out, state, state, 0, pipeline);
    EXPECT_EQ(Bytes(out), whole) << "stopped after " << stopAfter << " texels";
  }
}

TEST(StateBtf, AResumeOfAnotherRunIsRefused) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 8, 8, kCounts);
  const std::string state = dir.File("s.stateBTF");
  EXPECT_THROW(CompressRun(in, dir.File("a.codeBTF"), state, "", 5), Stop);
  // Another threshold: the refusal names the setting and both values.
  const std::vector<std::string> args = {in, dir.File("b.codeBTF")};
  const auto doc = test::CompressorDocument(
      test::Hfm10Pipeline(0.9) +
          "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>",
      args);
  compress::CompressorConfig config = test::ParseCompressorConfig(doc, args);
  config.state.resume = state;
  compress::CpuBackend cpu;
  try {
    compress::Compress(config, cpu);
    ADD_FAILURE() << "resumed a foreign state";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("another run"), std::string::npos) << e.what();
    EXPECT_NE(
        std::string(e.what()).find("Compressor/Pipeline/Node[id=P4]@threshold: '0.97' in the snapshot, '0.9' now"),
        std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("b.codeBTF")));
}

TEST(StateBtf, KilledCompressorProcessResumesToTheSameBytes) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 40, 40, kCounts);
  const std::string config = dir.File("c.xml");
  std::ofstream(config) << "<BTFCut version=\"1.0\"><Compressor><Compute backend=\"cpu\"/>" << StagedBody("")
                        << "<StateBTF texels=\"10\" seconds=\"0\"/></Compressor></BTFCut>\n";
  const std::string common = "'" + config + "' '" + in + "' ";
  ASSERT_EQ(
      test::RunTool("compressor", common + "'" + dir.File("whole.codeBTF") + "' --quiet", dir.Path().string()).exitCode,
      0);
  // Start a real process that snapshots after every texel, kill -9 it once a few snapshots
  // exist, at a time that varies from run to run, then resume from whatever it left.
  const std::string state = dir.File("s.stateBTF");
  const std::string killed = dir.File("killed.codeBTF");
  const std::string script = fmt::format(
      "{}/compressor {} '{}' --state '{}' --quiet --no-log-file --no-progress > /dev/null 2>&1 & pid=$!; "
      "n=0; while [ ! -f '{}' ] && [ $n -lt 2000 ]; do sleep 0.005; n=$((n+1)); done; "
      "sleep 0.0$(( $$ % 9 + 1 )); kill -9 $pid; wait $pid; exit 0",
      test::BinDir(), common, killed, state, state);
  const std::string scriptPath = dir.File("kill.sh");
  std::ofstream(scriptPath) << script << "\n";
  ASSERT_EQ(std::system(("bash '" + scriptPath + "'").c_str()), 0);
  ASSERT_TRUE(std::filesystem::exists(state));
  const std::uint64_t done = format::ReadStateBtf(state).texelsDone;
  EXPECT_GT(done, 0u);
  EXPECT_FALSE(std::filesystem::exists(killed)) << "the run finished before the kill: make the input larger";
  const test::ToolResult r =
      test::RunTool("compressor", common + "'" + killed + "' --resume '" + state + "' --quiet", dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(Bytes(killed), Bytes(dir.File("whole.codeBTF"))) << "killed after " << done << " texels";
}

TEST(StateBtf, BtfinfoSummarisesASnapshot) {
  // btfinfo's stateBTF case (utils/btfinfo/file_summary.cpp): progress, node sizes, fingerprint.
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 8, 8, kCounts);
  const std::string config = dir.File("c.xml");
  std::ofstream(config)
      << "<BTFCut version=\"1.0\"><Compressor><Compute backend=\"cpu\"/>" << test::Hfm10Pipeline(0.9)
      << "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>"
      << "<StateBTF texels=\"10\" seconds=\"0\"/></Compressor></BTFCut>\n";
  const std::string state = dir.File("s.stateBTF");
  ASSERT_EQ(test::RunTool("compressor",
                          fmt::format("'{}' '{}' '{}' --state '{}' --quiet", config, in, dir.File("o.codeBTF"), state),
                          dir.Path().string())
                .exitCode,
            0);
  const test::ToolResult text = test::RunTool("btfinfo", "'" + state + "' --verify", dir.Path().string());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("stateBTF"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("texels done:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("node 1:"), std::string::npos) << text.out;
  // A damaged snapshot fails cleanly with exit code 1.
  std::filesystem::resize_file(state, std::filesystem::file_size(state) - 3);
  EXPECT_EQ(test::RunTool("btfinfo", "'" + state + "'", dir.Path().string()).exitCode, 1);
}

}  // namespace
}  // namespace btf
