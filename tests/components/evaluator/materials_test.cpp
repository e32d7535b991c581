// The Evaluator on a set of materials in one codeBTF (thesis 3.6, format version 3): choosing a
// material by name or index (C++ and C API), each decoding its own texels on the C++ path and in
// the generated OpenCL code, and clear errors for a material the file does not hold.
#include "fixtures.h"

#include "btfcut/evaluator.h"
#include "btfcut/evaluator_c.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "compress/compressor.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

namespace btf {
namespace {

using eval::Interpolation;

// A 4x4 and a 6x4 synthetic material compressed together; the second one's texels at x = 4, 5
// exist only there, so reading the wrong root codebook cannot pass.
struct SetFile {
  test::TempDir dir;
  std::string path = dir.File("set.codeBTF");
  test::SyntheticOnion a, b;
  SetFile() {
    a = test::WriteSyntheticOnion(dir.File("a.onionBTF"), 4, 4, test::kEvalCounts);
    b = test::WriteSyntheticOnion(dir.File("b.onionBTF"), 6, 4, test::kEvalCounts);
    const std::string body =
        fmt::format(R"(<Materials><Material name="wool" file="{}"/><Material name="silk" file="{}"/></Materials>)",
                    dir.File("a.onionBTF"), dir.File("b.onionBTF")) +
        test::Hfm10Pipeline(0.95) +
        "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>";
    const auto doc = test::CompressorDocument(body, {path});
    compress::CpuBackend cpu;
    compress::Compress(test::ParseCompressorConfig(doc, {path}), cpu);
  }
};

const SetFile& Set() {
  static SetFile file;
  return file;
}

// Queries at every texel centre and every sample direction of material `index`, and what the
// reference decoder gives there.
void SampleQueries(const std::string& path, std::size_t index, std::vector<eval::Query>& queries,
                   std::vector<float>& reference) {
  const format::CodeBtf code = format::SelectMaterial(format::ReadCodeBtf(path), index);
  mlvq::TexelDecoder decoder(code, path);
  const auto& d = code.discretization;
  std::vector<float> texel(decoder.ValuesPerTexel());
  const std::uint32_t channels = code.material.Channels();
  for (std::uint32_t ty = 0; ty < code.material.height; ++ty)
    for (std::uint32_t tx = 0; tx < code.material.width; ++tx) {
      decoder.DecodeTexel(tx, ty, texel);
      std::uint64_t s = 0;
      for (double va : d.viewAzimuths)
        for (double ve : d.viewElevations)
          for (double al : d.alphas)
            for (double be : d.betas) {
              const geometry::Spherical light = geometry::OnionSlicesToSpherical(va, geometry::OnionSlices{al, be});
              eval::Query q;
              q.x = (tx + 0.5f) / static_cast<float>(code.material.width);
              q.y = (ty + 0.5f) / static_cast<float>(code.material.height);
              q.viewAzimuth = static_cast<float>(va);
              q.viewElevation = static_cast<float>(ve);
              q.lightAzimuth = static_cast<float>(light.azimuth);
              q.lightElevation = static_cast<float>(light.elevation);
              queries.push_back(q);
              for (std::uint32_t c = 0; c < channels; ++c) reference.push_back(texel[s * channels + c]);
              ++s;
            }
    }
}

TEST(EvaluatorMaterials, EachMaterialOfASetDecodesItsOwnTexelsOnBothPaths) {
  const SetFile& set = Set();
  EXPECT_EQ(eval::Material::ListMaterials(set.path), (std::vector<std::string>{"wool", "silk"}));
  for (std::size_t index : {0u, 1u}) {
    eval::Options o;
    o.backend = eval::Backend::kCpu;
    if (index == 1) o.materialName = "silk";
    eval::Material m = eval::Material::Load(set.path, o);
    EXPECT_EQ(m.Info().materialIndex, index);
    EXPECT_EQ(m.Info().name, index == 0 ? "wool" : "silk");
    EXPECT_EQ(m.Info().width, index == 0 ? 4u : 6u);
    EXPECT_EQ(m.Info().materials.size(), 2u);
    std::vector<eval::Query> queries;
    std::vector<float> reference;
    SampleQueries(set.path, index, queries, reference);
    std::vector<float> values(reference.size());
    m.EvaluateCpu(queries, values, {Interpolation::kNearest, eval::Wrap::kTile});
    // Nearest hits the entries the whole-texel decoder reads: equal up to rounding (as in
    // evaluator_test.cpp's DecodesTheCompressedDataAtEverySample).
    const auto same = test::Compare(values, reference, 1e-5, 1e-6);
    EXPECT_EQ(same.violations, 0u) << "material " << index << " worst " << same.worst;
  }
  // The generated OpenCL code reads the chosen material's root codebook: by index this time.
  eval::Options o;
  o.backend = eval::Backend::kOpenCL;
  o.materialIndex = 1;
  eval::Material cl = eval::Material::Load(set.path, o);
  ASSERT_TRUE(cl.UsesOpenCL());
  std::vector<eval::Query> queries;
  std::vector<float> reference;
  SampleQueries(set.path, 1, queries, reference);
  std::vector<float> values(reference.size());
  cl.Evaluate(queries, values, {Interpolation::kNearest, eval::Wrap::kTile});
  // evaluator_test.cpp's OpenCL tolerance: 1e-5 + 1e-4 relative; nearest may flip at exact ties
  // of a coordinate between two samples (at most 0.1 % of values).
  const auto same = test::Compare(values, reference, 1e-5, 1e-4);
  EXPECT_LE(same.violations, values.size() / 1000) << "worst " << same.worst;
}

TEST(EvaluatorMaterials, AMaterialTheFileDoesNotHoldIsTheCallersError) {
  const SetFile& set = Set();
  eval::Options o;
  o.backend = eval::Backend::kCpu;
  o.materialName = "linen";
  try {
    eval::Material::Load(set.path, o);
    ADD_FAILURE() << "loaded a missing material";
  } catch (const eval::Error& e) {
    EXPECT_EQ(e.Code(), eval::ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("wool, silk"), std::string::npos) << e.what();
  }
  o.materialName.clear();
  o.materialIndex = 2;
  EXPECT_THROW(eval::Material::Load(set.path, o), eval::Error);
}

TEST(EvaluatorMaterials, CApiOpensAMaterialByNameOrIndexAndListsThem) {
  const SetFile& set = Set();
  btfcut_material* handle = nullptr;
  ASSERT_EQ(btfcut_open_material(set.path.c_str(), BTFCUT_BACKEND_CPU, "silk", 0, &handle), BTFCUT_OK)
      << btfcut_last_error();
  btfcut_info info{};
  ASSERT_EQ(btfcut_get_info(handle, &info), BTFCUT_OK);
  EXPECT_EQ(info.width, 6u);
  std::uint32_t count = 0, index = 9;
  ASSERT_EQ(btfcut_get_material_count(handle, &count), BTFCUT_OK);
  EXPECT_EQ(count, 2u);
  ASSERT_EQ(btfcut_get_material_index(handle, &index), BTFCUT_OK);
  EXPECT_EQ(index, 1u);
  const char* name = nullptr;
  ASSERT_EQ(btfcut_get_material_name(handle, 0, &name), BTFCUT_OK);
  EXPECT_STREQ(name, "wool");
  EXPECT_EQ(btfcut_get_material_name(handle, 2, &name), BTFCUT_ERROR_INVALID_ARGUMENT);
  btfcut_close(handle);
  ASSERT_EQ(btfcut_open_material(set.path.c_str(), BTFCUT_BACKEND_CPU, nullptr, 0, &handle), BTFCUT_OK);
  ASSERT_EQ(btfcut_get_info(handle, &info), BTFCUT_OK);
  EXPECT_EQ(info.width, 4u);
  btfcut_close(handle);
  EXPECT_EQ(btfcut_open_material(set.path.c_str(), BTFCUT_BACKEND_CPU, "linen", 0, &handle),
            BTFCUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(handle, nullptr);
  EXPECT_EQ(btfcut_open_material(set.path.c_str(), BTFCUT_BACKEND_CPU, nullptr, 5, &handle),
            BTFCUT_ERROR_INVALID_ARGUMENT);
  // A version-2 golden file (one material) lists just its own material.
  const std::string golden = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF";
  ASSERT_EQ(btfcut_open(golden.c_str(), BTFCUT_BACKEND_CPU, &handle), BTFCUT_OK) << btfcut_last_error();
  ASSERT_EQ(btfcut_get_material_count(handle, &count), BTFCUT_OK);
  EXPECT_EQ(count, 1u);
  btfcut_close(handle);
  EXPECT_EQ(eval::Material::ListMaterials(golden).size(), 1u);
}

}  // namespace
}  // namespace btf
