// The resume fingerprint (compress/run_fingerprint.h) is derived from the effective config: a
// table changes every setting of a config that writes all of them, and each resume must be refused
// naming that setting; the settings that cannot change the bytes must not refuse it.
#include "btfcut/errors.h"
#include "btfcut/formats/state_btf.h"
#include "compress/compressor.h"
#include "compress/run_fingerprint.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

// Every attribute the Compressor reads that can change the bytes, written out (no defaults).
const std::string kBody = R"(<Compute backend="cpu" minWork="262144"/>
<Pipeline root="P4">
  <CompareUnit id="ssim" type="BlockSSIM" k1="0.01" k2="0.03" range="1" prune="true" index="true" candidates="8" indexDimensions="16" indexChecks="64"/>
  <CompareUnit id="scaled" type="BlockSSIMScaling" k1="0.01" k2="0.03" range="auto" prune="true" index="false"/>
  <Node id="P4" type="FindOrSplit" compare="scaled" child="P3" threshold="0.97" search="first" lock="false" cache="true" orderCache="false" rotate="false" mirror="false"/>
  <Node id="P3" type="FindOrSplit" compare="scaled" child="M" threshold="0.97"/>
  <Node id="M" type="FindOrPass" compare="scaled" child="YCC" threshold="0.97"/>
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels"><Output channels="1" target="P2"/><Output channels="2" target="I2"/></Node>
  <Node id="P2" type="FindOrSplit" compare="ssim" child="P1" threshold="0.97"/>
  <Node id="P1" type="FindOrSave" compare="scaled" threshold="0.97" bits="8"/>
  <Node id="I2" type="FindOrSplit" compare="ssim" child="I1" threshold="0.97"/>
  <Node id="I1" type="FindOrSave" compare="ssim" threshold="0.97"/>
</Pipeline>
<Stages>
  <Stage name="first" texels="10%" order="halton" seed="1" lock="false" threshold="0.99"><Node id="M" threshold="0.98" search="first" lock="false" cache="true" orderCache="true"/></Stage>
  <Stage name="rest" texels="rest" order="random" seed="3"/>
</Stages>
<WindowManager><Window size="3" sigma="1.5"/><Cache size="64MiB"/></WindowManager>
<CodeBTF><Options optimizeCodebooks="true" floatBits="8" hdrLuminanceBits="16" huffman="auto"/></CodeBTF>
<Quality measure="true"/>
<RawSize views="81" lights="81"/>
)";

struct Change {
  const char* from;  // occurs exactly once in kBody
  const char* to;
  const char* key;  // the setting the refusal must name
};

// One row per setting; structural ones (ids, children, targets) rename or rewire elements and
// show as a differing key too, so one row each is enough for them.
const Change kChanges[] = {
    {R"(backend="cpu")", R"(backend="opencl")", "Compressor/Compute@backend"},
    {R"(minWork="262144")", R"(minWork="1024")", "Compressor/Compute@minWork"},
    {R"(type="BlockSSIM" k1)", R"(type="SSIM" k1)", "Compressor/Pipeline/CompareUnit[id=ssim]@type"},
    {R"(type="BlockSSIM" k1="0.01")", R"(type="BlockSSIM" k1="0.02")", "Compressor/Pipeline/CompareUnit[id=ssim]@k1"},
    {R"(k2="0.03" range="1")", R"(k2="0.05" range="1")", "Compressor/Pipeline/CompareUnit[id=ssim]@k2"},
    {R"(range="1")", R"(range="2")", "Compressor/Pipeline/CompareUnit[id=ssim]@range"},
    {R"(range="1" prune="true")", R"(range="1" prune="false")", "Compressor/Pipeline/CompareUnit[id=ssim]@prune"},
    {R"(prune="true" index="true")", R"(prune="true" index="false")", "Compressor/Pipeline/CompareUnit[id=ssim]@index"},
    {R"(candidates="8")", R"(candidates="2")", "Compressor/Pipeline/CompareUnit[id=ssim]@candidates"},
    {R"(indexDimensions="16")", R"(indexDimensions="8")", "Compressor/Pipeline/CompareUnit[id=ssim]@indexDimensions"},
    {R"(indexChecks="64")", R"(indexChecks="32")", "Compressor/Pipeline/CompareUnit[id=ssim]@indexChecks"},
    {R"(id="P4" type="FindOrSplit")", R"(id="P4" type="FindOrPass")", "Compressor/Pipeline/Node[id=P4]@type"},
    {R"(compare="scaled" child="P3")", R"(compare="ssim" child="P3")", "Compressor/Pipeline/Node[id=P4]@compare"},
    {R"(child="P3" threshold="0.97" search)", R"(child="P3" threshold="0.9" search)",
     "Compressor/Pipeline/Node[id=P4]@threshold"},
    {R"(search="first" lock="false" cache="true" orderCache="false")",
     R"(search="best" lock="false" cache="true" orderCache="false")", "Compressor/Pipeline/Node[id=P4]@search"},
    {R"(search="first" lock="false" cache="true" orderCache="false")",
     R"(search="first" lock="true" cache="true" orderCache="false")", "Compressor/Pipeline/Node[id=P4]@lock"},
    {R"(lock="false" cache="true" orderCache="false")", R"(lock="false" cache="false" orderCache="false")",
     "Compressor/Pipeline/Node[id=P4]@cache"},
    {R"(orderCache="false" rotate)", R"(orderCache="true" rotate)", "Compressor/Pipeline/Node[id=P4]@orderCache"},
    {R"(rotate="false")", R"(rotate="true")", "Compressor/Pipeline/Node[id=P4]@rotate"},
    {R"(mirror="false")", R"(mirror="true")", "Compressor/Pipeline/Node[id=P4]@mirror"},
    {R"(transform="auto")", R"(transform="identity")", "Compressor/Pipeline/Node[id=YCC]@transform"},
    {R"(<Output channels="1" target="P2"/><Output channels="2" target="I2"/>)",
     R"(<Output channels="2" target="I2"/><Output channels="1" target="P2"/>)",
     "Compressor/Pipeline/Node[id=LC]/Output[1]@channels"},
    {R"(bits="8")", R"(bits="10")", "Compressor/Pipeline/Node[id=P1]@bits"},
    {R"(name="first")", R"(name="start")", "Compressor/Stages/Stage[name=start]@name"},
    {R"(texels="10%")", R"(texels="20%")", "Compressor/Stages/Stage[name=first]@texels"},
    {R"(order="halton")", R"(order="sequential")", "Compressor/Stages/Stage[name=first]@order"},
    {R"(seed="3")", R"(seed="4")", "Compressor/Stages/Stage[name=rest]@seed"},
    {R"(seed="1" lock="false")", R"(seed="1" lock="true")", "Compressor/Stages/Stage[name=first]@lock"},
    {R"(threshold="0.99")", R"(threshold="0.995")", "Compressor/Stages/Stage[name=first]@threshold"},
    {R"(threshold="0.98")", R"(threshold="0.985")", "Compressor/Stages/Stage[name=first]/Node[id=M]@threshold"},
    {R"(threshold="0.98" search="first")", R"(threshold="0.98" search="none")",
     "Compressor/Stages/Stage[name=first]/Node[id=M]@search"},
    {R"(search="first" lock="false" cache="true" orderCache="true")",
     R"(search="first" lock="true" cache="true" orderCache="true")",
     "Compressor/Stages/Stage[name=first]/Node[id=M]@lock"},
    {R"(lock="false" cache="true" orderCache="true")", R"(lock="false" cache="false" orderCache="true")",
     "Compressor/Stages/Stage[name=first]/Node[id=M]@cache"},
    {R"(cache="true" orderCache="true")", R"(cache="true" orderCache="false")",
     "Compressor/Stages/Stage[name=first]/Node[id=M]@orderCache"},
    {R"(<Stage name="rest" texels="rest" order="random" seed="3"/>)",
     R"(<Stage name="rest" texels="rest" order="random" seed="3"><Node id="P3" cache="false"/></Stage>)",
     "Compressor/Stages/Stage[name=rest]/Node[id=P3]@id"},
    {R"(size="3")", R"(size="5")", "Compressor/WindowManager/Window@size"},
    {R"(sigma="1.5")", R"(sigma="2")", "Compressor/WindowManager/Window@sigma"},
    {R"(optimizeCodebooks="true")", R"(optimizeCodebooks="false")", "Compressor/CodeBTF/Options@optimizeCodebooks"},
    {R"(floatBits="8")", R"(floatBits="10")", "Compressor/CodeBTF/Options@floatBits"},
    {R"(hdrLuminanceBits="16")", R"(hdrLuminanceBits="12")", "Compressor/CodeBTF/Options@hdrLuminanceBits"},
    {R"(huffman="auto")", R"(huffman="off")", "Compressor/CodeBTF/Options@huffman"},
    {R"(measure="true")", R"(measure="false")", "Compressor/Quality@measure"},
    {R"(views="81")", R"(views="40")", "Compressor/RawSize@views"},
    {R"(lights="81")", R"(lights="40")", "Compressor/RawSize@lights"},
};

// Settings that name and wire elements: the pipeline check rejects a change of one alone (a node
// left unreachable), and a rewiring changes keys and other lines (the rows for Output order and
// Stage@name show it), so they need no row of their own.
const std::set<std::string> kWiring = {"Compressor/Pipeline@root", "Compressor/Pipeline/CompareUnit@id",
                                       "Compressor/Pipeline/Node@id", "Compressor/Pipeline/Node@child",
                                       "Compressor/Pipeline/Node/Output@target"};

std::string Replaced(const Change& c) {
  std::string body = kBody;
  const std::size_t at = body.find(c.from);
  EXPECT_NE(at, std::string::npos) << c.from;
  EXPECT_EQ(body.find(c.from, at + 1), std::string::npos) << "not unique: " << c.from;
  if (at != std::string::npos) body.replace(at, std::strlen(c.from), c.to);
  return body;
}

using Stop = test::StopRun;

class ResumeFingerprint : public ::testing::Test {
 protected:
  void SetUp() override {
    in_ = dir_.File("in.onionBTF");
    test::WriteSyntheticOnion(in_, 8, 8, kCounts);
    state_ = dir_.File("s.stateBTF");
    // A snapshot after 5 texels of the run kBody describes.
    EXPECT_THROW(Run(kBody, dir_.File("a.codeBTF"), state_, "", 5), Stop);
    ASSERT_TRUE(std::filesystem::exists(state_));
  }

  void Run(const std::string& body, const std::string& out, const std::string& state, const std::string& resume,
           std::uint64_t stopAfter, std::uint64_t interval = 1) {
    const std::vector<std::string> args = {in_, out};
    const std::string snapshots =
        state.empty() ? std::string()
                      : fmt::format("<StateBTF target=\"{}\" texels=\"{}\" seconds=\"0\"/>", state, interval);
    const auto doc = test::CompressorDocument(body + snapshots, args);
    compress::CompressorConfig config = test::ParseCompressorConfig(doc, args);
    config.state.resume = resume;
    test::CompressStoppingAfter(config, stopAfter);
  }

  test::TempDir dir_;
  std::string in_, state_;
};

TEST_F(ResumeFingerprint, ChangingAnySettingRefusesTheResumeNamingIt) {
  std::set<std::string> named;
  for (const Change& c : kChanges) {
    const std::string out = dir_.File("b.codeBTF");
    const std::string body = Replaced(c);
    try {
      Run(body, out, dir_.File("b.stateBTF"), state_, 0);
      ADD_FAILURE() << "resumed after changing " << c.key;
    } catch (const DataError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("another run"), std::string::npos) << c.key << ": " << what;
      EXPECT_NE(what.find(c.key), std::string::npos) << "the refusal does not name " << c.key << ": " << what;
      named.insert(c.key);
    } catch (const Error& e) {
      ADD_FAILURE() << c.key << ": not a refused resume but " << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(out)) << c.key;
  }
  // The table changes every kind of setting kBody writes, so that a setting the reader gains later
  // and this config writes needs a row here or a reason in ResumeFreeSettings().
  std::set<std::string> kinds;
  for (const std::string& key : named) kinds.insert(compress::SettingName(key));
  const auto doc = test::CompressorDocument(kBody, {in_, "x"});
  for (const config::Setting& s : doc.Tool("Compressor").Flatten()) {
    const std::string kind = compress::SettingName(s.key);
    const auto& free = compress::ResumeFreeSettings();
    if (kWiring.count(kind) || std::find(free.begin(), free.end(), kind) != free.end()) continue;
    EXPECT_TRUE(kinds.count(kind)) << "no row of kChanges changes a " << kind;
  }
}

TEST_F(ResumeFingerprint, AnotherInputOfTheSameShapeIsRefused) {
  // Same size, shape and texels, another recorded source size: only the content tells them apart.
  const std::string other = dir_.File("other.onionBTF");
  test::WriteSyntheticOnion(other, 8, 8, kCounts, 3, false, 9, 9);
  ASSERT_EQ(std::filesystem::file_size(other), std::filesystem::file_size(in_));
  std::filesystem::rename(other, in_);
  try {
    Run(kBody, dir_.File("b.codeBTF"), "", state_, 0);
    ADD_FAILURE() << "resumed on another input";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("input[0] crc32"), std::string::npos) << e.what();
  }
}

TEST_F(ResumeFingerprint, SnapshotIntervalAndPathsMayChangeAndTheBytesStayTheSame) {
  // The uninterrupted run, then a resume with another interval, state file, output path and
  // window cache size (every ResumeFreeSettings() entry this config can hold).
  Run(kBody, dir_.File("whole.codeBTF"), "", "", 0);
  const Change cache{R"(<Cache size="64MiB"/>)", R"(<Cache size="1MiB"/>)", ""};
  Run(Replaced(cache), dir_.File("resumed.codeBTF"), dir_.File("elsewhere.stateBTF"), state_, 0, 1000);
  EXPECT_EQ(test::Slurp(dir_.File("resumed.codeBTF")), test::Slurp(dir_.File("whole.codeBTF")));
  for (std::string_view free : compress::ResumeFreeSettings()) {
    EXPECT_EQ(compress::RunFingerprint(
                  test::ParseCompressorConfig(test::CompressorDocument(kBody, {in_, "x"}), {in_, "x"}), "cpu")
                  .find(std::string(free) + " ="),
              std::string::npos);
  }
}

TEST_F(ResumeFingerprint, AVersion1SnapshotIsRefusedSayingWhy) {
  // Version 1's fingerprint left out settings: the reader must not trust such a snapshot.
  std::string bytes = test::Slurp(state_);
  const std::uint32_t one = 1;
  std::memcpy(bytes.data() + 8, &one, 4);
  const std::string old = dir_.File("v1.stateBTF");
  std::ofstream(old, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    format::ReadStateBtf(old);
    ADD_FAILURE() << "read a version-1 snapshot";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("version 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start the run again"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace btf
