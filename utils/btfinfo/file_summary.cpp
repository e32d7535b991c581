// btfinfo's header descriptions; directions are reported in degrees, as users think of them.
#include "file_summary.h"

#include "btfcut/errors.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/formats/pca_btf.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/formats/temp_btf.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

namespace btf::info {
namespace {

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

nlohmann::json Degrees(const std::vector<double>& radians) {
  nlohmann::json list = nlohmann::json::array();
  for (double r : radians) list.push_back(Degrees(r));
  return list;
}

nlohmann::json Directions(const std::vector<SphericalDirection>& directions) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : directions) list.push_back({Degrees(d.elevation), Degrees(d.azimuth)});
  return list;
}

nlohmann::json Material(const MaterialInfo& m) {
  return {{"name", m.name},
          {"source", m.source},
          {"width", m.width},
          {"height", m.height},
          {"channels", m.Channels()},
          {"channel_names", m.channelNames},
          {"color_space", m.colorSpace},
          {"dynamic_range", ToString(m.dynamicRange)}};
}

nlohmann::json Encoding(const SampleEncoding& e) {
  nlohmann::json json = {{"type", ToString(e.type)}, {"transfer", ToString(e.transfer)}};
  if (e.transfer == Transfer::kGamma) json["gamma"] = e.gamma;
  return json;
}

nlohmann::json Container(const format::TexelFileReader& reader) {
  const format::TexelLayout& layout = reader.Layout();
  return {
      {"version", reader.Version()},      {"file_bytes", reader.FileSize()},           {"texels", layout.texelCount},
      {"texel_bytes", layout.texelBytes}, {"texels_per_block", layout.texelsPerBlock}, {"blocks", layout.BlockCount()}};
}

// The modifiers byte of a codeBTF node (docs/formats.md), by name.
nlohmann::json Modifiers(const mlvq::NodeLayout& node) {
  nlohmann::json names = nlohmann::json::array();
  if (node.scaling) names.push_back("scaling");
  if (node.rotate) names.push_back("rotation");
  if (node.mirror) names.push_back("mirror");
  return names;
}

// "scaling on A, B; rotation on R" over the nodes' modifiers, or "none".
std::string ModifierText(const nlohmann::json& pipeline) {
  std::string text;
  for (const char* modifier : {"scaling", "rotation", "mirror"}) {
    std::string nodes;
    for (const auto& n : pipeline) {
      for (const auto& m : n["modifiers"]) {
        if (m == modifier) nodes += (nodes.empty() ? "" : ", ") + n["id"].get<std::string>();
      }
    }
    if (!nodes.empty()) text += fmt::format("{}{} on {}", text.empty() ? "" : "; ", modifier, nodes);
  }
  return text.empty() ? "none" : text;
}

using Line = std::function<void(const std::string& key, const std::string& value)>;

// The opening lines of the compressed formats' text (codeBTF, pcaBTF): what they share.
void CompressedOpening(const nlohmann::json& summary, const Line& line) {
  const auto& m = summary["material"];
  const auto& n = summary["discretization"]["counts"];
  line("file", summary["file"].get<std::string>());
  line("format", summary["format"].get<std::string>());
  line("version", std::to_string(summary["container"]["version"].get<int>()));
  line("file size", fmt::format("{} bytes", summary["container"]["file_bytes"].get<std::uint64_t>()));
  line("material", m["name"].get<std::string>());
  line("texels", fmt::format("{} x {}, {} channels, {}", m["width"].get<unsigned>(), m["height"].get<unsigned>(),
                             m["channels"].get<unsigned>(), m["dynamic_range"].get<std::string>()));
  line("discretization",
       fmt::format("{} x {} x {} x {}", n[0].get<int>(), n[1].get<int>(), n[2].get<int>(), n[3].get<int>()));
  line("compressor", summary["compressor"].get<std::string>());
}

}  // namespace

nlohmann::json Summarize(const std::string& path, bool verify) {
  nlohmann::json summary;
  summary["file"] = path;
  const format::Kind kind = format::DetectKind(path);
  summary["format"] = format::KindName(kind);
  switch (kind) {
    case format::Kind::kTempBtf: {
      format::TempBtfReader reader(path);
      const auto& h = reader.Header();
      summary["container"] = Container(reader.Container());
      summary["material"] = Material(h.material);
      summary["encoding"] = Encoding(h.encoding);
      summary["views"] = {{"count", h.views.size()}, {"directions_deg", Directions(h.views)}};
      summary["lights"] = {{"count", h.lights.size()}, {"directions_deg", Directions(h.lights)}};
      summary["samples_per_texel"] = h.SamplesPerTexel();
      if (verify) reader.Container().VerifyAll();
      break;
    }
    case format::Kind::kOnionBtf: {
      format::OnionBtfReader reader(path);
      const auto& h = reader.Header();
      const auto& d = h.discretization;
      summary["container"] = Container(reader.Container());
      summary["material"] = Material(h.material);
      summary["encoding"] = Encoding(h.encoding);
      summary["discretization"] = {
          {"view_azimuths_deg", Degrees(d.viewAzimuths)},
          {"view_elevations_deg", Degrees(d.viewElevations)},
          {"alphas_deg", Degrees(d.alphas)},
          {"betas_deg", Degrees(d.betas)},
          {"counts", {d.viewAzimuths.size(), d.viewElevations.size(), d.alphas.size(), d.betas.size()}}};
      summary["resampler"] = h.resampler;
      summary["source_directions"] = {{"views", h.sourceViews}, {"lights", h.sourceLights}};
      summary["values_per_texel"] = h.ValuesPerTexel();
      if (verify) reader.Container().VerifyAll();
      break;
    }
    case format::Kind::kCodeBtf: {
      // The whole file is validated on reading (sizes, structure, every section's checksum).
      const format::CodeBtf code = format::ReadCodeBtf(path);
      // ReadCodeBtf checked the file's size against its header for the file's own version.
      summary["container"] = {{"version", format::FileVersion(path)}, {"file_bytes", std::filesystem::file_size(path)}};
      summary["material"] = Material(code.material);
      const auto& d = code.discretization;
      summary["discretization"] = {
          {"counts", {d.viewAzimuths.size(), d.viewElevations.size(), d.alphas.size(), d.betas.size()}}};
      summary["compressor"] = code.compressor;
      summary["source_samples_per_texel"] = code.sourceSamplesPerTexel;
      summary["codec"] = code.factor ? "factor" : "mlvq";
      if (code.factor) {  // no pipeline: the factor code's channels (docs/formats.md, "Factor-coded codeBTF")
        static const char* const kDomains[] = {"identity", "ycbcr", "sqrt-ycbcr"};
        nlohmann::json channels = nlohmann::json::array();
        for (const factor::CodedChannel& ch : code.factor->channels) {
          channels.push_back(
              {{"components", ch.Components()}, {"step", ch.step}, {"mean_range", {ch.meanMinimum, ch.meanMaximum}}});
        }
        summary["factor"] = {{"domain", kDomains[static_cast<int>(code.factor->domain)]}, {"channels", channels}};
        break;  // ReadCodeBtf checked and inflated every stream: --verify adds nothing
      }
      nlohmann::json nodes = nlohmann::json::array();
      for (const auto& n : code.pipeline.nodes) {
        nlohmann::json children = nlohmann::json::array();
        for (std::uint32_t c : n.children) children.push_back(code.pipeline.nodes[c].id);
        nodes.push_back({{"id", n.id},
                         {"type", mlvq::ToString(n.type)},
                         {"children", children},
                         {"depth", n.depth},
                         {"channels", {n.channelFirst, n.channelCount}},
                         {"scaling", n.scaling},
                         {"modifiers", Modifiers(n)}});
      }
      summary["pipeline"] = nodes;
      nlohmann::json books = nlohmann::json::array();
      std::uint64_t total = 0;
      for (const auto& s : code.codebooks) {
        const auto& n = code.pipeline.nodes[s.node];
        std::uint64_t huffmanGroups = 0;  // column groups stored as canonical Huffman codes
        for (const auto& g : s.codebook.groups) huffmanGroups += g.huffman.empty() ? 0 : 1;
        books.push_back({{"node", n.id},
                         {"type", mlvq::ToString(n.type)},
                         {"entries", s.codebook.rows},
                         {"columns", n.entry.size()},
                         {"row_bits", s.codebook.RowBits()},
                         {"bytes", s.codebook.bits.size()},
                         {"huffman_groups", huffmanGroups}});
        total += s.codebook.bits.size();
      }
      // The set of materials sharing the codebooks (3.6); material 0 is "material" above, and its
      // root is the Materials codebook.
      nlohmann::json materials = nlohmann::json::array();
      for (std::size_t i = 0; i < code.MaterialCount(); ++i) {
        const MaterialInfo& m = code.MaterialAt(i);
        const std::uint64_t rootBytes =
            i == 0 ? code.codebooks.at(0).codebook.bits.size() : code.moreMaterials[i - 1].root.bits.size();
        if (i > 0) total += rootBytes;
        materials.push_back(
            {{"index", i}, {"name", m.name}, {"width", m.width}, {"height", m.height}, {"root_bytes", rootBytes}});
      }
      summary["materials"] = materials;
      summary["codebooks"] = books;
      summary["codebook_bytes"] = total;
      if (verify) {
        for (std::size_t i = 0; i < code.MaterialCount(); ++i)
          format::UnpackCodebooks(path, format::SelectMaterial(code, i));
      }
      break;
    }
    case format::Kind::kStateBtf: {
      // Reading checks magic, version, sizes and the payload CRC, so --verify adds nothing here.
      const format::StateBtf state = format::ReadStateBtf(path);
      summary["container"] = {{"version", format::FileVersion(path)}};
      summary["stage"] = state.stage;
      summary["stage_texels"] = state.stageTexels;
      summary["texels_done"] = state.texelsDone;
      nlohmann::json nodes = nlohmann::json::array();
      for (std::size_t i = 0; i < state.nodes.size(); ++i) {
        const auto& n = state.nodes[i];
        nodes.push_back({{"index", i},
                         {"columns", n.columns},
                         {"rows", n.columns ? n.words.size() / n.columns : 0},
                         {"words", n.words.size()},
                         {"extra_words", n.extra.size()}});
      }
      summary["nodes"] = nodes;
      // The fingerprint is the run's settings as text (compress/run_fingerprint.h): shown in
      // full in the JSON, its first line in the text summary.
      summary["fingerprint"] = state.fingerprint;
      break;
    }
    case format::Kind::kPcaBtf: {
      // Reading checks every field, size and section checksum, so --verify adds nothing here.
      const format::PcaBtf pca = format::ReadPcaBtf(path);
      summary["container"] = {{"version", format::FileVersion(path)}, {"file_bytes", format::PcaBtfFileBytes(pca)}};
      summary["material"] = Material(pca.material);
      const auto& d = pca.discretization;
      summary["discretization"] = {
          {"counts", {d.viewAzimuths.size(), d.viewElevations.size(), d.alphas.size(), d.betas.size()}}};
      summary["compressor"] = pca.compressor;
      summary["source_directions"] = {{"views", pca.sourceViews}, {"lights", pca.sourceLights}};
      summary["transform"] = pca.transform;
      summary["bits"] = pca.bits;
      nlohmann::json channels = nlohmann::json::array();
      for (std::size_t c = 0; c < pca.channels.size(); ++c) {
        channels.push_back({{"name", pca.material.channelNames[c]},
                            {"components", pca.channels[c].components},
                            {"value_range", {pca.channels[c].values.minimum, pca.channels[c].values.maximum}}});
      }
      summary["channels"] = channels;
      break;
    }
  }
  if (verify) summary["verified"] = true;
  return summary;
}

std::string SummaryText(const nlohmann::json& summary) {
  std::string text;
  const auto line = [&](const std::string& key, const std::string& value) {
    text += fmt::format("{:<22} {}\n", key + ":", value);
  };
  if (summary["format"] == "codeBTF" && summary["codec"] == "factor") {
    CompressedOpening(summary, line);
    line("codec", fmt::format("factor ({} domain)", summary["factor"]["domain"].get<std::string>()));
    std::size_t c = 0;
    for (const auto& ch : summary["factor"]["channels"]) {
      line(fmt::format("channel {}", c++),
           fmt::format("{} components, step {}", ch["components"].get<std::uint32_t>(), ch["step"].get<double>()));
    }
    if (summary.contains("verified")) line("checks", "every stream inflated, every decoded value bounded");
    return text;
  }
  if (summary["format"] == "codeBTF") {
    CompressedOpening(summary, line);
    if (summary["materials"].size() > 1) {
      for (const auto& mat : summary["materials"]) {
        line(fmt::format("material {}", mat["index"].get<std::size_t>()),
             fmt::format("{} ({} x {} texels, root codebook {} bytes)", mat["name"].get<std::string>(),
                         mat["width"].get<unsigned>(), mat["height"].get<unsigned>(),
                         mat["root_bytes"].get<std::uint64_t>()));
      }
    }
    line("pipeline nodes", std::to_string(summary["pipeline"].size()));
    line("modifiers", ModifierText(summary["pipeline"]));
    for (const auto& b : summary["codebooks"]) {
      line("codebook " + b["node"].get<std::string>(),
           fmt::format("{} entries x {} columns, {} bits per entry, {} bytes ({})", b["entries"].get<std::uint64_t>(),
                       b["columns"].get<std::uint64_t>(), b["row_bits"].get<std::uint64_t>(),
                       b["bytes"].get<std::uint64_t>(), b["type"].get<std::string>()));
    }
    line("codebook bytes", std::to_string(summary["codebook_bytes"].get<std::uint64_t>()));
    if (summary.contains("verified")) line("checks", "all indices in range, all values finite");
    return text;
  }
  if (summary["format"] == "stateBTF") {
    line("file", summary["file"].get<std::string>());
    line("format", "stateBTF");
    line("version", std::to_string(summary["container"]["version"].get<int>()));
    line("texels done", std::to_string(summary["texels_done"].get<std::uint64_t>()));
    line("stage", fmt::format("{} ({} texels of it done)", summary["stage"].get<std::uint32_t>(),
                              summary["stage_texels"].get<std::uint64_t>()));
    for (const auto& n : summary["nodes"]) {
      line(fmt::format("node {}", n["index"].get<std::size_t>()),
           fmt::format("{} rows x {} columns, {} extra words", n["rows"].get<std::uint64_t>(),
                       n["columns"].get<std::uint32_t>(), n["extra_words"].get<std::uint64_t>()));
    }
    const std::string f = summary["fingerprint"].get<std::string>();
    line("fingerprint",
         fmt::format("{} bytes, starts '{}'", f.size(), f.substr(0, std::min<std::size_t>(f.find('\n'), 60))));
    return text;
  }
  if (summary["format"] == "pcaBTF") {
    CompressedOpening(summary, line);
    line("transform", std::to_string(summary["transform"].get<unsigned>()));
    line("bits per code", std::to_string(summary["bits"].get<unsigned>()));
    for (const auto& c : summary["channels"]) {
      line("channel " + c["name"].get<std::string>(),
           fmt::format("{} components", c["components"].get<std::uint32_t>()));
    }
    if (summary.contains("verified")) line("checks", "every field, size and section checksum");
    return text;
  }
  const auto list = [](const nlohmann::json& values) {
    std::string out;
    for (const auto& v : values) out += (out.empty() ? "" : " ") + fmt::format("{:g}", v.get<double>());
    return out;
  };
  line("file", summary["file"].get<std::string>());
  line("format", summary["format"].get<std::string>());
  const auto& c = summary["container"];
  line("version", std::to_string(c["version"].get<int>()));
  line("file size", fmt::format("{} bytes", c["file_bytes"].get<std::uint64_t>()));
  const auto& m = summary["material"];
  line("material", m["name"].get<std::string>());
  line("source", m["source"].get<std::string>());
  line("texels", fmt::format("{} x {}", m["width"].get<unsigned>(), m["height"].get<unsigned>()));
  std::string names;
  for (const auto& n : m["channel_names"]) names += (names.empty() ? "" : ",") + n.get<std::string>();
  line("channels", fmt::format("{} ({})", m["channels"].get<unsigned>(), names));
  line("color space", m["color_space"].get<std::string>());
  line("dynamic range", m["dynamic_range"].get<std::string>());
  const auto& e = summary["encoding"];
  line("samples", e["type"].get<std::string>() + ", transfer " + e["transfer"].get<std::string>() +
                      (e.contains("gamma") ? fmt::format(" {:g}", e["gamma"].get<double>()) : ""));
  if (summary.contains("views")) {
    line("views", std::to_string(summary["views"]["count"].get<std::size_t>()));
    line("lights", std::to_string(summary["lights"]["count"].get<std::size_t>()));
    line("samples per texel", std::to_string(summary["samples_per_texel"].get<std::uint64_t>()));
  }
  if (summary.contains("discretization")) {
    const auto& d = summary["discretization"];
    const auto& n = d["counts"];
    line("discretization", fmt::format("{} view azimuths x {} view elevations x {} alpha x {} beta", n[0].get<int>(),
                                       n[1].get<int>(), n[2].get<int>(), n[3].get<int>()));
    line("view azimuths deg", list(d["view_azimuths_deg"]));
    line("view elevations deg", list(d["view_elevations_deg"]));
    line("alphas deg", list(d["alphas_deg"]));
    line("betas deg", list(d["betas_deg"]));
    line("resampler", summary["resampler"].get<std::string>());
    line("measured directions",
         fmt::format("{} views x {} lights", summary["source_directions"]["views"].get<unsigned>(),
                     summary["source_directions"]["lights"].get<unsigned>()));
    line("values per texel", std::to_string(summary["values_per_texel"].get<std::uint64_t>()));
  }
  line("blocks", fmt::format("{} of {} texels ({} bytes per texel)", c["blocks"].get<std::uint64_t>(),
                             c["texels_per_block"].get<std::uint64_t>(), c["texel_bytes"].get<std::uint64_t>()));
  if (summary.contains("verified")) line("checksums", "all blocks verified");
  return text;
}

}  // namespace btf::info
