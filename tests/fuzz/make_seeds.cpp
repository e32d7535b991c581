// Writes the fuzz seed corpora (corpus/<target>/) from the format tests' fixtures, the Evaluator's
// golden codeBTFs and our bundled configs: small valid inputs from which mutations start.
// Usage: fuzz_make_seeds SOURCE_DIR CORPUS_DIR (scripts/fuzz.sh --seeds); the output is committed.
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/pca_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/formats/temp_btf.h"
#include "library/formats/format_fixtures.h"
#include "preview/raster_file.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>

namespace fs = std::filesystem;
using namespace btf;

namespace {

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void TempSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  for (SampleType type : {SampleType::kU8, SampleType::kF16}) {
    format::TempBtfHeader h =
        test::SmallTempHeader(type, type == SampleType::kU8 ? Transfer::kGamma : Transfer::kLinear);
    const std::string path = (dir / (type == SampleType::kU8 ? "u8_gamma.tempBTF" : "f16.tempBTF")).string();
    format::TempBtfWriter writer(path, h);
    std::vector<std::byte> records(h.material.TexelCount() * h.TexelBytes());
    for (std::size_t i = 0; i < records.size(); ++i) records[i] = static_cast<std::byte>(i * 37 % 251);
    if (type == SampleType::kF16) {
      for (std::size_t i = 1; i < records.size(); i += 2) records[i] = std::byte{0x3c};  // f16 near 1: finite
    }
    writer.AppendRaw(records);
    writer.Commit();
  }
}

void OnionSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  for (SampleType type : {SampleType::kF16, SampleType::kF32}) {
    const format::OnionBtfHeader h = test::SmallOnionHeader(type);
    format::OnionBtfWriter writer((dir / (type == SampleType::kF16 ? "f16.onionBTF" : "f32.onionBTF")).string(), h);
    writer.AppendLinear(test::RandomValues(h.material.TexelCount() * h.ValuesPerTexel(), 0.0f, 1.0f));
    writer.Commit();
  }
}

void StateSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  format::StateBtf state;  // as StateBtf.RoundTripAndEveryTruncationOrCorruptionFails writes it
  state.fingerprint = "Compressor/Pipeline@root = P4\ninput[0] bytes = 100\n";
  state.stage = 1;
  state.stageTexels = 7;
  state.texelsDone = 12;
  state.nodes = {{2, {1, 2, 3, 4}, {1, 0}}, {0, {}, {}}, {3, {9, 8, 7}, {}}};
  format::WriteStateBtf((dir / "three_nodes.stateBTF").string(), state);
}

void PcaSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  const format::OnionBtfHeader onion = test::SmallOnionHeader(SampleType::kF32);
  for (unsigned bits : {8u, 16u}) {
    format::PcaBtf pca;
    pca.material = onion.material;
    pca.discretization = onion.discretization;
    pca.compressor = "fuzz seed";
    pca.bits = static_cast<std::uint8_t>(bits);
    for (std::size_t c = 0; c < onion.material.Channels(); ++c) {
      format::PcaChannel ch;
      ch.components = 1;
      ch.values = {0.0f, 1.0f};
      ch.ranges.assign(3, {-1.0f, 1.0f});
      ch.codes.resize(pca.ChannelCodes(1));
      for (std::size_t i = 0; i < ch.codes.size(); ++i)
        ch.codes[i] = static_cast<std::uint16_t>((i * 53) % (bits == 8 ? 256 : 65536));
      pca.channels.push_back(ch);
    }
    format::WritePcaBtf((dir / fmt::format("k1_{}bit.pcaBTF", bits)).string(), pca);
  }
}

void RasterSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  preview::RasterFileWriter writer((dir / "two_subimages.btfraster").string(), 2, 2, {"directional", "environment"},
                                   {1, 2});
  for (int pass = 0; pass < 3; ++pass) {
    preview::LightPass p;
    p.raster.Resize(2, 2);
    for (std::size_t i = 0; i < p.raster.PixelCount(); ++i) {
      p.raster.coords[i].x = 0.5f * static_cast<float>(i);
      p.raster.valid[i] = static_cast<std::uint8_t>(i % 2);
    }
    p.label = pass == 0 ? "directional 0" : fmt::format("environment {}", pass - 1);
    writer.Append(p);
  }
  writer.Commit();
}

// A bundled config whose first two includes become inc.xml and more.xml (the harness's second and
// third files); further includes are dropped.
void ConfigSeeds(const fs::path& source, const fs::path& dir) {
  const fs::path configs = source / "data" / "configs";
  const std::regex src(" src=\"([^\"]+)\"");
  for (const char* name : {"compress.xml", "resample.xml", "preprocess_ubo2003.xml", "compare.xml"}) {
    const std::string original = ReadText(configs / name);
    std::string top, files[2];
    std::size_t n = 0;
    auto from = original.cbegin();
    for (std::sregex_iterator it(original.begin(), original.end(), src), end; it != end; ++it, ++n) {
      top.append(from, (*it)[0].first);
      if (n < 2) {
        files[n] = ReadText(configs / (*it)[1].str());
        top += n == 0 ? " src=\"inc.xml\"" : " src=\"more.xml\"";
      }
      from = (*it)[0].second;
    }
    top.append(from, original.cend());
    WriteText(dir / (fs::path(name).stem().string() + ".xml"),
              top + std::string(1, '\0') + files[0] + std::string(1, '\0') + files[1]);
  }
  WriteText(dir / "markers_and_override.xml",
            "<BTFCut version=\"1.0\"><Tool a=\"BTFCUT_ARG1\"><Window src=\"inc.xml\" size=\"5\"/>"
            "<Path>BTFCUT_TEMP_DIR/x_BTFCUT_ARG2</Path><Size size=\"1.5GiB\"/></Tool></BTFCut>" +
                std::string(1, '\0') +
                "<Window size=\"3\" sigma=\"1.5\" threshold=\"0.97\"><Inner src=\"more.xml\"/></Window>" +
                std::string(1, '\0') + "<Inner id=\"x\" value=\"1\"/>");
}

void ObjSeeds(const fs::path& dir) {
  WriteText(dir / "quad.obj",
            "# a quad\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
            "s off\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
  WriteText(dir / "negative_indices.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf -3/-3/-1 -2/-2/-1 -1/-1/-1\n");
}

void RawNameSeeds(const fs::path& dir) {
  // Names from tests/core/preprocessor/names_test.cpp, one layout each, and a view folder.
  const std::vector<std::pair<std::string, std::string>> names = {{"ubo2003", "00008 tl015 pl120 tv030 pv330.jpg"},
                                                                  {"ubo2003_short", "1 tl0 pl0 tv0 pv0.JPEG"},
                                                                  {"atrium_hdr", "00008 tl000 pl000 tv075 pv345.hdr"},
                                                                  {"utia", "tl075_pl345_tv060_pv018.exr"},
                                                                  {"view_folder", "tv090_pv000"}};
  for (const auto& [file, name] : names) WriteText(dir / file, name);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_make_seeds SOURCE_DIR CORPUS_DIR\n";
    return 2;
  }
  const fs::path source = argv[1], corpus = argv[2];
  try {
    TempSeeds(corpus / "temp_btf");
    OnionSeeds(corpus / "onion_btf");
    StateSeeds(corpus / "state_btf");
    PcaSeeds(corpus / "pca_btf");
    RasterSeeds(corpus / "btfraster");
    ConfigSeeds(source, corpus / "config");
    ObjSeeds(corpus / "obj");
    RawNameSeeds(corpus / "raw_names");
    fs::create_directories(corpus / "code_btf");
    for (const char* golden : {"ldr_hfm10.codeBTF", "hdr_hfm10.codeBTF"}) {
      fs::copy_file(source / "tests/components/evaluator/golden" / golden, corpus / "code_btf" / golden,
                    fs::copy_options::overwrite_existing);
    }
    // codeBTF version 4: the codec byte of an MLVQ file, and a factor-coded file (codec 1).
    for (const char* golden : {"ldr_hfm10_v4.codeBTF", "small_factor_v4.codeBTF"}) {
      fs::copy_file(source / "tests/library/formats/golden" / golden, corpus / "code_btf" / golden,
                    fs::copy_options::overwrite_existing);
    }
  } catch (const std::exception& e) {
    std::cerr << "fuzz_make_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
