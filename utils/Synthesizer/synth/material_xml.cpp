// Parsing of the material XML. Degrees in the file, radians in Material; lists of per-channel
// values are config lists ("0.8 0.5 0.3", or one value for every channel).
#include "synth/material_xml.h"

#include "btfcut/errors.h"
#include "synth/material_check.h"

#include <algorithm>
#include <filesystem>

namespace btf::synth {
namespace {

using config::Node;

// Per-channel values: `channels` numbers, or one number meaning all channels.
std::vector<float> Channels(const Node& node, std::string_view attribute, int channels, float fallback) {
  if (!node.Has(attribute)) return std::vector<float>(channels, fallback);
  std::vector<float> values = node.GetList<float>(attribute);
  if (values.size() != 1 && static_cast<int>(values.size()) != channels)
    node.Fail(fmt::format("attribute '{}' needs 1 or {} values (one per channel), got {}", attribute, channels,
                          values.size()));
  for (const float value : values) {
    if (!(value >= 0.0f) || value > 1e6f)
      node.Fail(fmt::format("attribute '{}': {} is not a number in 0..1e6", attribute, value));
  }
  if (values.size() == 1) values.assign(channels, values[0]);
  return values;
}

const std::vector<std::pair<std::string, Pattern>> kPatterns = {{"constant", Pattern::kConstant},
                                                                {"noise", Pattern::kNoise},
                                                                {"weave", Pattern::kWeave},
                                                                {"tiles", Pattern::kTiles},
                                                                {"image", Pattern::kImage}};

AlbedoParams ParseAlbedo(const Node& n, const Material& m) {
  AlbedoParams a;
  a.pattern = n.GetEnum("pattern", kPatterns, Pattern::kConstant);
  if (a.pattern == Pattern::kImage) {
    std::filesystem::path file = n.Get<std::string>("file");
    if (file.is_relative()) file = std::filesystem::path(n.File()).parent_path() / file;
    a.file = file.string();
    a.fileGamma = n.GetInRange("gamma", 0.1, 10.0, 1.0);
    return a;
  }
  a.colorA = Channels(n, "colorA", m.channels, 0.5f);
  a.colorB = a.pattern == Pattern::kConstant ? a.colorA : Channels(n, "colorB", m.channels, 0.1f);
  if (a.pattern != Pattern::kConstant) {
    a.scale = n.GetInRange("scale", 1.0, 1e4, 8.0);
    a.logMix = n.GetEnum("mix", {{"linear", false}, {"log", true}}, false);
  }
  a.drift = n.GetInRange("drift", 0.0, 0.95, 0.0);
  if (a.pattern == Pattern::kNoise) a.octaves = n.GetInRange("octaves", 1, 8, 3);
  if (a.pattern == Pattern::kTiles) a.grout = n.GetInRange("grout", 0.0, 1e4, 1.0);
  return a;
}

HeightFieldParams ParseHeightField(const Node& n) {
  HeightFieldParams h;
  h.enabled = n.Get<bool>("enabled", true);
  h.pattern = n.GetEnum("pattern", {{"noise", Pattern::kNoise}, {"weave", Pattern::kWeave}, {"tiles", Pattern::kTiles}},
                        Pattern::kNoise);
  h.amplitude = n.GetInRange("amplitude", 0.0, 1e3, 1.0);
  h.scale = n.GetInRange("scale", 1.0, 1e4, 8.0);
  if (h.pattern == Pattern::kNoise) h.octaves = n.GetInRange("octaves", 1, 8, 3);
  h.parallax = n.Get<bool>("parallax", true);
  h.masking = n.Get<bool>("masking", false);
  h.shadows = n.Get<bool>("shadows", true);
  h.normals = n.Get<bool>("normals", true);
  if (h.masking && !h.parallax)
    n.Fail("masking=\"true\" needs parallax=\"true\" (masking is the exact form of parallax)");
  return h;
}

SpecularLobe ParseLobe(const Node& n, int channels) {
  SpecularLobe s;
  s.model = n.GetEnum("model", {{"ggx", LobeModel::kGgx}, {"lafortune", LobeModel::kLafortune}}, LobeModel::kGgx);
  s.color = Channels(n, "color", channels, 0.04f);
  s.rotation = Radians(n.GetInRange("rotation", -360.0, 360.0, 0.0));
  if (s.model == LobeModel::kGgx) {
    if (n.Has("alpha")) {
      s.alphaX = s.alphaY = n.GetInRange("alpha", 1e-3, 1.0);
    } else {
      s.alphaX = n.GetInRange("alphaX", 1e-3, 1.0, 0.2);
      s.alphaY = n.GetInRange("alphaY", 1e-3, 1.0, s.alphaX);
    }
    s.fresnel = n.Get<bool>("fresnel", true);
    s.roughnessVariation = n.GetInRange("roughnessVariation", 0.0, 0.95, 0.0);
    s.roughnessScale = n.GetInRange("roughnessScale", 1.0, 1e4, 8.0);
    s.roughnessDrift = n.GetInRange("roughnessDrift", 0.0, 0.95, 0.0);
  } else {
    s.cx = n.GetInRange("cx", -100.0, 100.0, -1.0);
    s.cy = n.GetInRange("cy", -100.0, 100.0, s.cx);
    s.cz = n.GetInRange("cz", -100.0, 100.0, 1.0);
    s.exponent = n.GetInRange("exponent", 0.0, 1e5, 20.0);
  }
  return s;
}

OutputParams ParseOutput(const Node& n, int channels) {
  OutputParams o;
  if (!n) return o;
  o.layout = n.GetEnum("layout", {{"ubo2003", Layout::kUbo2003}, {"utia", Layout::kUtia}, {"atrium", Layout::kAtrium}},
                       Layout::kUbo2003);
  const ImageFormat byLayout = o.layout == Layout::kUbo2003  ? ImageFormat::kJpeg
                               : o.layout == Layout::kAtrium ? ImageFormat::kHdr
                               : channels == 3               ? ImageFormat::kPng
                                                             : ImageFormat::kExr;
  o.format = n.GetEnum(
      "format",
      {{"jpg", ImageFormat::kJpeg}, {"png", ImageFormat::kPng}, {"exr", ImageFormat::kExr}, {"hdr", ImageFormat::kHdr}},
      byLayout);
  if (o.format == ImageFormat::kJpeg) o.gamma = n.GetInRange("gamma", 0.1, 10.0, 2.2);
  if (o.format == ImageFormat::kExr) {
    o.colorSpace = n.GetEnum("colorSpace", {{"rgb", ColorSpace::kRgb}, {"xyz", ColorSpace::kXyz}}, ColorSpace::kRgb);
    if (n.Has("channelNames")) o.channelNames = n.GetList<std::string>("channelNames");
  }
  o.intensity = n.GetInRange("intensity", 1e-12, 1e12, 1.0);
  o.exposure = n.GetInRange("exposure", -60.0, 60.0, 0.0);
  if (const std::string problem = FindOutputProblem(o, channels); !problem.empty()) n.Fail(problem);
  return o;
}

std::vector<Ring> ParseRings(const Node& n) {
  const std::vector<Node> rings = n.Children("Ring");
  if (n.Has("preset")) {
    const int preset = n.GetEnum<int>("preset", {{"ubo81", 0}, {"ubo151", 1}});
    if (!rings.empty()) n.Fail("give either preset or <Ring> elements, not both");
    return preset == 1 ? Ubo151Rings() : Ubo81Rings();
  }
  if (rings.empty())
    n.Fail("needs preset=\"ubo81\" or \"ubo151\" or at least one <Ring elevation count azimuthOffset>");
  std::vector<Ring> list;
  for (const Node& r : rings) {
    list.push_back({r.GetInRange("elevation", 0.0, 90.0), r.GetInRange("count", 1, 3600),
                    r.GetInRange("azimuthOffset", -360.0, 360.0, 0.0)});
    if (list.back().elevationDeg == 0.0 && list.back().count != 1)
      r.Fail("the ring at elevation 0 is one direction (count=\"1\")");
  }
  return list;
}

// The set, then minElevation/maxElevation (keep that band, e.g. grazing lights only), then drop
// (indices into what is left: holes in the sampling, as when a gonioreflectometer skips a position).
std::vector<Direction> ParseDirections(const Node& n) {
  if (!n) return MakeDirections(Ubo81Rings());
  std::vector<Direction> set = MakeDirections(ParseRings(n));
  const double lo = n.GetInRange("minElevation", 0.0, 90.0, 0.0);
  const double hi = n.GetInRange("maxElevation", 0.0, 90.0, 90.0);
  if (lo > hi) n.Fail(fmt::format("minElevation {} is above maxElevation {}", lo, hi));
  set = WithinElevations(set, lo, hi);
  if (set.empty()) n.Fail(fmt::format("no direction of the set lies within elevations {}..{} degrees", lo, hi));
  if (n.Has("drop")) {
    std::vector<int> drop;
    for (const int index : n.GetList<int>("drop")) {
      if (index < 0 || index >= static_cast<int>(set.size()))
        n.Fail(fmt::format("drop: {} is not a direction index in 0..{}", index, set.size() - 1));
      if (std::find(drop.begin(), drop.end(), index) != drop.end())
        n.Fail(fmt::format("drop: index {} given twice", index));
      drop.push_back(index);
    }
    if (drop.empty()) n.Fail("drop needs at least one direction index");
    if (drop.size() == set.size()) n.Fail("drop would remove every direction of the set");
    std::sort(drop.rbegin(), drop.rend());
    for (int index : drop) set.erase(set.begin() + index);
  }
  return set;
}

DirectionPair ParsePair(const Node& n, const Material& m) {
  return {n.GetInRange("view", 0, static_cast<int>(m.views.size()) - 1),
          n.GetInRange("light", 0, static_cast<int>(m.lights.size()) - 1)};
}

DefectParams ParseDefects(const Node& n, const Material& m) {
  DefectParams d;
  if (!n) return d;
  d.noiseSigma = n.GetInRange("noise", 0.0, 1e6, 0.0);
  d.noiseSeed = n.Get<unsigned>("noiseSeed", 0u);
  d.jpegQuality = n.GetInRange("jpegQuality", 1, 100, 95);
  if (n.Has("jpegQuality") && m.output.format != ImageFormat::kJpeg) n.Fail("jpegQuality applies to JPEG output only");
  for (const Node& c : n.Children("Missing")) {
    d.missing.push_back(ParsePair(c, m));
    for (std::size_t k = 0; k + 1 < d.missing.size(); ++k)
      if (d.missing[k].view == d.missing.back().view && d.missing[k].light == d.missing.back().light)
        c.Fail("this direction is already missing");
  }
  for (const Node& c : n.Children("Duplicate")) d.duplicates.push_back(ParsePair(c, m));
  return d;
}

}  // namespace

Material ParseMaterial(const config::Document& document) {
  const Node root = document.Root();
  root.Get<std::string>("version");  // checked by the loader; read so that it counts as known
  const Node n = document.Tool("Material");
  Material m;
  m.name = n.Get<std::string>("name");
  m.width = n.GetInRange("width", 1, 16384);
  m.height = n.GetInRange("height", 1, 16384);
  m.channels = n.GetInRange("channels", 1, 64, 3);
  m.seed = n.Get<unsigned>("seed", 1u);
  const Node albedo = n.Child("Albedo");
  if (albedo) {
    m.albedo = ParseAlbedo(albedo, m);
  } else {
    m.albedo.colorA = m.albedo.colorB = std::vector<float>(m.channels, 0.5f);
  }
  if (const Node h = n.Child("HeightField")) m.heightField = ParseHeightField(h);
  for (const Node& s : n.Children("Specular")) {
    const bool enabled = s.Get<bool>("enabled", true);
    const SpecularLobe lobe = ParseLobe(s, m.channels);
    if (enabled) m.specular.push_back(lobe);
  }
  if (const Node s = n.Child("Subsurface")) {
    m.subsurface.enabled = s.Get<bool>("enabled", true);
    m.subsurface.radius = s.GetInRange("radius", 0.01, 1e3, 1.5);
    m.subsurface.fraction = s.GetInRange("fraction", 0.0, 1.0, 0.5);
  }
  if (const Node e = n.Child("Emission")) {
    if (!e.Has("color")) e.Fail("needs color (per-channel radiance added to every sample)");
    const std::vector<float> color = Channels(e, "color", m.channels, 0.0f);
    if (e.Get<bool>("enabled", true)) m.emission = color;
  }
  m.output = ParseOutput(n.Child("Output"), m.channels);
  m.views = ParseDirections(n.Child("Views"));
  m.lights = ParseDirections(n.Child("Lights"));
  m.defects = ParseDefects(n.Child("Defects"), m);
  for (const char* single : {"Albedo", "HeightField", "Subsurface", "Emission", "Output", "Views", "Lights", "Defects"})
    if (n.Children(single).size() > 1) n.Children(single)[1].Fail(fmt::format("<{}> may appear only once", single));
  root.CheckAllUsed();
  if (const std::string problem = FindProblem(m); !problem.empty()) n.Fail(problem);
  return m;
}

Material LoadMaterial(const std::string& path, const config::Markers& markers) {
  return ParseMaterial(config::Document::Load(path, markers));
}

Material ParseMaterialXml(std::string_view xml, const std::string& fileName, const config::Markers& markers) {
  return ParseMaterial(config::Document::Parse(xml, fileName, markers));
}

}  // namespace btf::synth
