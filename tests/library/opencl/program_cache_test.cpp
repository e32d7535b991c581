// Program building on the real driver: cache hits do not rebuild, every key field matters, a build
// failure reports the program name and the full build log (with #line file names), launches round
// up.
#include "btfcut/opencl/program_cache.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "btfcut/errors.h"
#include "btfcut/opencl/context.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/source_loader.h"

namespace btf::opencl {
namespace {

// Writes gid + offset; OFFSET comes from the #define prelude.
constexpr const char* kIotaSource = R"(
__kernel void Iota(__global uint* out, const uint count) {
  const uint gid = get_global_id(0);
  if (gid >= count) return;
  out[gid] = gid + OFFSET;
}
)";

class ProgramCacheTest : public ::testing::Test {
 protected:
  // One context per process (each ctest job is its own process); builds take seconds on PoCL.
  // Created in SetUp, not SetUpTestSuite: gtest reports a throw there as "skipped", not failed.
  void SetUp() override {
    if (!context_) context_ = std::make_unique<Context>();
  }
  static void TearDownTestSuite() { context_.reset(); }
  static inline std::unique_ptr<Context> context_;
};

TEST_F(ProgramCacheTest, SecondBuildIsACacheHit) {
  ProgramCache& programs = context_->Programs();
  const std::string source = std::string("#define OFFSET 7u\n") + kIotaSource;
  const std::size_t before = programs.BuildCount();
  const cl::Program first = programs.BuildSource("iota", source);
  EXPECT_EQ(programs.BuildCount(), before + 1);
  const cl::Program second = programs.BuildSource("iota (again)", source);
  EXPECT_EQ(programs.BuildCount(), before + 1);  // not rebuilt
  EXPECT_EQ(first(), second());                  // the very same cl_program

  // Different options are a different program.
  const cl::Program optimised = programs.BuildSource("iota", source, "-cl-fast-relaxed-math");
  EXPECT_EQ(programs.BuildCount(), before + 2);
  EXPECT_NE(optimised(), first());

  // And the program works: 1000 items (no multiple of 64) with the guard against the rounded-up
  // range.
  const std::size_t count = 1000;
  cl::Buffer out(context_->ClContext(), CL_MEM_WRITE_ONLY, (count + 64) * sizeof(cl_uint));
  std::vector<cl_uint> sentinel(count + 64, 0xdeadbeefu);
  context_->Queue().enqueueWriteBuffer(out, CL_TRUE, 0, sentinel.size() * sizeof(cl_uint), sentinel.data());
  cl::Kernel kernel = MakeKernel(first, "Iota");
  kernel.setArg(0, out);
  kernel.setArg(1, static_cast<cl_uint>(count));
  Launch1D(context_->Queue(), kernel, count, 64).wait();
  std::vector<cl_uint> result(count + 64);
  context_->Queue().enqueueReadBuffer(out, CL_TRUE, 0, result.size() * sizeof(cl_uint), result.data());
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(result[i], i + 7) << i;
  for (std::size_t i = count; i < result.size(); ++i) ASSERT_EQ(result[i], 0xdeadbeefu) << i;
  Launch1D(context_->Queue(), kernel, 0).wait();  // nothing to do is not an error
  EXPECT_THROW(MakeKernel(first, "NoSuchKernel"), OpenCLError);
}

TEST_F(ProgramCacheTest, BuildFailureReportsNameAndLogWithOriginalFileLines) {
  // The error sits in an included header: the log must point at that header's line via #line.
  const char* temp = std::getenv("BTFCUT_TEMP_DIR");
  const std::filesystem::path dir =
      std::filesystem::path(temp != nullptr ? temp : std::filesystem::temp_directory_path().string()) /
      "program_cache_test";
  std::filesystem::create_directories(dir / "broken");
  std::ofstream(dir / "broken/helper.h") << "// helper\nfloat Helper(float x) { return x * undefinedThing; }\n";
  std::ofstream(dir / "broken/broken.cl")
      << "#include \"helper.h\"\n__kernel void K(__global float* x) { x[0] = Helper(x[0]); }\n";
  ASSERT_EQ(setenv(kSourceDirVariable, dir.c_str(), 1), 0);
  std::string message;
  std::int32_t code = 0;
  try {
    context_->Programs().Build("broken/broken.cl", "#define UNUSED 1");
  } catch (const OpenCLError& error) {
    message = error.what();
    code = error.Code();
  }
  unsetenv(kSourceDirVariable);
  ASSERT_FALSE(message.empty()) << "the build should have failed";
  EXPECT_EQ(code, CL_BUILD_PROGRAM_FAILURE);
  EXPECT_NE(message.find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos) << message;
  EXPECT_NE(message.find("'broken/broken.cl'"), std::string::npos) << message;  // the program's name
  EXPECT_NE(message.find("build log:"), std::string::npos) << message;
  EXPECT_NE(message.find("undefinedThing"), std::string::npos) << message;     // the log itself
  EXPECT_NE(message.find("broken/helper.h:2"), std::string::npos) << message;  // #line worked
}

TEST(ProgramKeyTest, EveryFieldChangesTheKey) {
  DeviceInfo device;
  // append, not operator=: GCC 12 warns falsely (-Wrestrict) on assigning a literal here.
  device.platformName.append("P");
  device.deviceName.append("D");
  device.driverVersion.append("1.0");
  const std::uint64_t base = ProgramKey("src", "-O", device);
  EXPECT_EQ(ProgramKey("src", "-O", device), base);
  EXPECT_NE(ProgramKey("src2", "-O", device), base);
  EXPECT_NE(ProgramKey("src", "-O2", device), base);
  EXPECT_NE(ProgramKey("sr", "c-O", device), base);  // fields are length-prefixed
  for (std::string DeviceInfo::*field :
       {&DeviceInfo::platformName, &DeviceInfo::deviceName, &DeviceInfo::driverVersion}) {
    DeviceInfo changed = device;
    changed.*field += "x";
    EXPECT_NE(ProgramKey("src", "-O", changed), base);
  }
}

TEST(LaunchTest, RoundsUpToMultiples) {
  EXPECT_EQ(RoundUpToMultiple(0, 64), 0u);
  EXPECT_EQ(RoundUpToMultiple(1, 64), 64u);
  EXPECT_EQ(RoundUpToMultiple(64, 64), 64u);
  EXPECT_EQ(RoundUpToMultiple(1000, 64), 1024u);
  EXPECT_EQ(RoundUpToMultiple(10, 3), 12u);
  EXPECT_THROW(RoundUpToMultiple(10, 0), InternalError);
}

}  // namespace
}  // namespace btf::opencl
