// Faults around a real compressor process (issue 15.5): a file-size limit, a read-only output
// folder, an input deleted or cut short mid-run, and a writer killed mid-write. Each must end in a
// clear error that names the file, or in the uninterrupted run's bytes, and must never leave a
// file under the output's name that is not whole. (The kill -9 at 20 moments across the stages is
// a benchmark: scripts/faults/kill-resume.sh.)
#include "btfcut/io/atomic_file.h"

#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

// A small config on the C++ backend (no OpenCL: the read-only case runs as another user, who has
// no PoCL cache), snapshotting after every texel so that "did it work before failing" is visible.
std::string WriteConfig(const test::TempDir& dir, const std::string& state = "") {
  const std::string path = dir.File("c.xml");
  std::ofstream(path) << "<BTFCut version=\"1.0\"><Compressor><Compute backend=\"cpu\"/>" << test::Hfm10Pipeline(0.97)
                      << "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>"
                      << (state.empty() ? "" : "<StateBTF target=\"" + state + "\" texels=\"1\" seconds=\"0\"/>")
                      << "</Compressor></BTFCut>\n";
  return path;
}

// Runs `command` under bash; returns the exit status and what it wrote to stderr.
test::ToolResult Shell(const test::TempDir& dir, const std::string& command) {
  const std::string script = dir.File("run.sh"), err = dir.File("run.stderr");
  std::ofstream(script) << command << "\n";
  const int status = std::system(("bash '" + script + "' 2> '" + err + "' > /dev/null < /dev/null").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", test::Slurp(err)};
}

// Files in `folder` whose name starts with the output's hidden temporary prefix.
int Temporaries(const std::filesystem::path& folder, const std::string& name) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    n += e.path().filename().string().starts_with("." + name + ".tmp.");
  return n;
}

std::string Compressor(const std::string& config, const std::string& in, const std::string& out,
                       const std::string& extra = "") {
  return fmt::format("{}/compressor '{}' '{}' '{}' --quiet --no-log-file --no-progress {}", test::BinDir(), config, in,
                     out, extra);
}

TEST(Faults, AFileSizeLimitGivesAClearErrorAndNoOutput) {
  // ulimit -f is what a full disk looks like to one process without privileges: writes past the
  // limit fail (EFBIG; the tools ignore SIGXFSZ, whose default would kill them silently).
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 16, 16, kCounts);
  const std::string out = dir.File("o.codeBTF");
  const std::string config = WriteConfig(dir);
  ASSERT_EQ(Shell(dir, Compressor(config, in, out)).exitCode, 0);
  const std::uintmax_t bytes = std::filesystem::file_size(out);
  std::filesystem::remove(out);
  ASSERT_GT(bytes, 1024u) << "the output must exceed the 1 KiB limit below";
  const test::ToolResult r = Shell(dir, "ulimit -f 1; " + Compressor(config, in, out));  // 1 KiB
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << "the error must name the output: " << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(Temporaries(dir.Path(), "o.codeBTF"), 0) << "the failed write's temporary must be removed";
}

TEST(Faults, AReadOnlyOutputFolderFailsBeforeAnyWork) {
  test::TempDir dir;
  const std::string in = dir.File("in.onionBTF");
  test::WriteSyntheticOnion(in, 8, 8, kCounts);
  const std::filesystem::path readOnly = dir.Path() / "read-only", writable = dir.Path() / "writable";
  std::filesystem::create_directories(readOnly);
  std::filesystem::create_directories(writable);
  std::filesystem::permissions(readOnly, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                             std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                             std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  std::filesystem::permissions(writable, std::filesystem::perms::all);
  const std::string state = (writable / "s.stateBTF").string(), out = (readOnly / "o.codeBTF").string();
  // Root writes into any folder, so as root the tool runs as nobody (CI runs as root); the test
  // folder and the input are world-readable.
  std::filesystem::permissions(dir.Path(), std::filesystem::perms::all);
  const std::string asUser = geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  const test::ToolResult r = Shell(dir, asUser + Compressor(WriteConfig(dir, state), in, out));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(state)) << "a snapshot means the search ran before the output path was checked";
}

// A synthetic onionBTF long enough to act on mid-way, its uninterrupted codeBTF, and a config that
// snapshots every texel (so "mid-way" is visible as the snapshot's existence).
struct MidRunCase {
  test::TempDir dir;
  std::string in = dir.File("in.onionBTF"), whole = dir.File("whole.codeBTF"), out = dir.File("o.codeBTF");
  std::string state = dir.File("s.stateBTF"), config;
  test::ToolResult wholeRun;
  MidRunCase() {
    test::WriteSyntheticOnion(in, 24, 24, kCounts);
    config = WriteConfig(dir, state);
    wholeRun = Shell(dir, Compressor(config, in, whole, "--state " + dir.File("w.stateBTF")));
  }
};

// Compresses IN into OUT and runs the shell command ACTION on IN once the first snapshot exists
// (so the run is mid-way, its input open); returns the compressor's result.
test::ToolResult CompressWhileActingOnTheInput(const test::TempDir& dir, const std::string& config,
                                               const std::string& in, const std::string& out, const std::string& state,
                                               const std::string& action) {
  return Shell(dir, fmt::format("{} & pid=$!; n=0; while [ ! -f '{}' ] && [ $n -lt 4000 ]; do sleep 0.005; "
                                "n=$((n+1)); done; {} '{}'; wait $pid",
                                Compressor(config, in, out), state, action, in));
}

TEST(Faults, AnInputDeletedMidRunGivesTheSameBytesAndItsResumeAClearError) {
  // The compressor reads its input through a descriptor it keeps open, so deleting the file
  // (a cleanup script, a user's rm) cannot change the result; only a later resume misses it.
  const MidRunCase c;
  ASSERT_EQ(c.wholeRun.exitCode, 0) << c.wholeRun.err;
  const test::ToolResult r = CompressWhileActingOnTheInput(c.dir, c.config, c.in, c.out, c.state, "rm");
  ASSERT_FALSE(std::filesystem::exists(c.in));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(test::Slurp(c.out), test::Slurp(c.whole));
  const test::ToolResult resumed =
      Shell(c.dir, Compressor(c.config, c.in, c.dir.File("r.codeBTF"), "--resume '" + c.state + "'"));
  EXPECT_EQ(resumed.exitCode, 1);
  EXPECT_NE(resumed.err.find(c.in), std::string::npos) << "the error must name the missing input: " << resumed.err;
  EXPECT_FALSE(std::filesystem::exists(c.dir.File("r.codeBTF")));
}

TEST(Faults, AnInputCutShortMidRunGivesAClearErrorOrTheSameBytes) {
  // Truncating the file in place (another tool rewriting it) does reach the open descriptor: the
  // run must then stop with an error naming the input, never crash or write a codeBTF of
  // something else; if everything had been read before the cut, the bytes are the whole run's.
  const MidRunCase c;
  ASSERT_EQ(c.wholeRun.exitCode, 0) << c.wholeRun.err;
  const test::ToolResult r = CompressWhileActingOnTheInput(c.dir, c.config, c.in, c.out, c.state, "truncate -s 4096");
  if (r.exitCode == 0) {
    EXPECT_EQ(test::Slurp(c.out), test::Slurp(c.whole));
  } else {
    EXPECT_EQ(r.exitCode, 1) << "a crash, not an error: " << r.err;
    EXPECT_NE(r.err.find(c.in), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(c.out));
  }
}

TEST(Faults, AKilledWritersTemporaryIsRemovedByTheNextWriterOfThatOutput) {
  test::TempDir dir;
  const std::string out = dir.File("o.bin");
  // A child writes the output's temporary and dies by SIGKILL before Commit, as kill -9 would.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    io::AtomicFile file(out);
    file.Write("partial", 7);
    std::fflush(nullptr);
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(Temporaries(dir.Path(), "o.bin"), 1) << "the killed writer leaves its temporary behind";
  EXPECT_FALSE(std::filesystem::exists(out)) << "and nothing under the output's own name";
  // A temporary of a live process (this one, under a name our own writer would not use) and one
  // of another host stay: they may be being written.
  std::ofstream(dir.File(".o.bin.tmp.other-host.1")) << "x";
  io::WriteFileAtomically(out, "whole");
  EXPECT_EQ(test::Slurp(out), "whole");
  EXPECT_EQ(Temporaries(dir.Path(), "o.bin"), 1);
  EXPECT_TRUE(std::filesystem::exists(dir.File(".o.bin.tmp.other-host.1")));
}

TEST(Faults, CheckOutputCreatableNamesTheOutputAndLeavesNothing) {
  test::TempDir dir;
  const std::string out = dir.File("sub/o.bin");
  io::CheckOutputCreatable(out);  // creates the folder, as the writer would
  EXPECT_TRUE(std::filesystem::is_directory(dir.File("sub")));
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(Temporaries(dir.Path() / "sub", "o.bin"), 0);
  std::ofstream(dir.File("file")) << "x";
  try {
    io::CheckOutputCreatable(dir.File("file/o.bin"));  // the folder is a file
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(dir.File("file/o.bin")), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace btf
