// Parsing of the Compressor's XML: strict (unknown attributes are errors at CheckAllUsed), typed,
// ranges checked here, nothing clamped.
#include "compress/compressor_config.h"

#include "btfcut/opencl/options_from_config.h"
#include "common/color_transforms.h"

#include <algorithm>

namespace btf::compress {

const char* ToString(SearchMode mode) {
  switch (mode) {
    case SearchMode::kFirst:
      return "first";
    case SearchMode::kBest:
      return "best";
    case SearchMode::kNone:
      return "none";
  }
  return "?";
}

const char* ToString(TexelOrder order) {
  switch (order) {
    case TexelOrder::kSequential:
      return "sequential";
    case TexelOrder::kRandom:
      return "random";
    case TexelOrder::kHalton:
      return "halton";
  }
  return "?";
}

namespace {

const std::vector<std::pair<std::string, SearchMode>> kSearchModes = {
    {"first", SearchMode::kFirst}, {"best", SearchMode::kBest}, {"none", SearchMode::kNone}};

const std::vector<std::pair<std::string, mlvq::NodeType>> kNodeTypes = {
    {"FindOrPass", mlvq::NodeType::kFindOrPass},       {"FindOrSave", mlvq::NodeType::kFindOrSave},
    {"FindOrSplit", mlvq::NodeType::kFindOrSplit},     {"Lookup", mlvq::NodeType::kLookup},
    {"SplitChannels", mlvq::NodeType::kSplitChannels}, {"Transform", mlvq::NodeType::kTransform},
    {"Materials", mlvq::NodeType::kMaterials}};

NodeSettings ReadSettings(const config::Node& e, NodeSettings s) {
  s.threshold = e.GetInRange<double>("threshold", -1.0, 1.0, s.threshold);
  s.search = e.GetEnum("search", kSearchModes, s.search);
  s.lock = e.Get<bool>("lock", s.lock);
  s.cache = e.Get<bool>("cache", s.cache);
  s.orderCache = e.Get<bool>("orderCache", s.orderCache);
  return s;
}

}  // namespace

PipelineConfig ReadPipelineConfig(const config::Node& element) {
  PipelineConfig p;
  p.where = element;
  p.root = element.Get<std::string>("root");
  for (const config::Node& u : element.Children("CompareUnit")) {
    CompareUnitConfig c;
    c.where = u;
    c.id = u.Get<std::string>("id");
    c.type = u.Get<std::string>("type");
    c.k1 = u.GetInRange<double>("k1", 0.0, 1.0, c.k1);
    c.k2 = u.GetInRange<double>("k2", 0.0, 1.0, c.k2);
    // "auto" (or no attribute) leaves the range to the pipeline; anything else must be a number.
    if (u.Has("range") && u.Get<std::string>("range") != "auto") c.range = u.GetInRange<double>("range", 1e-9, 1e9);
    c.prune = u.Get<bool>("prune", c.prune);
    c.index.enabled = u.Get<bool>("index", c.index.enabled);
    c.index.candidates = u.GetInRange<std::uint32_t>("candidates", 1, 4096, c.index.candidates);
    c.index.dimensions = u.GetInRange<std::uint32_t>("indexDimensions", 1, 1024, c.index.dimensions);
    c.index.checks = u.GetInRange<std::uint32_t>("indexChecks", 1, 1u << 20, c.index.checks);
    p.compareUnits.push_back(c);
  }
  for (const config::Node& n : element.Children("Node")) {
    NodeConfig c;
    c.where = n;
    c.id = n.Get<std::string>("id");
    c.type = n.GetEnum("type", kNodeTypes);
    if (c.type == mlvq::NodeType::kMaterials) {
      n.Fail("node type Materials is the automatic root of every pipeline and cannot be configured");
    }
    const bool compares = c.type == mlvq::NodeType::kFindOrPass || c.type == mlvq::NodeType::kFindOrSave ||
                          c.type == mlvq::NodeType::kFindOrSplit;
    if (compares) {
      c.compare = n.Get<std::string>("compare");
      c.settings = ReadSettings(n, c.settings);
      if (n.Has("hdrThreshold")) c.hdrThreshold = n.GetInRange<double>("hdrThreshold", -1.0, 1.0);
      c.rotate = n.Get<bool>("rotate", false);
      c.mirror = n.Get<bool>("mirror", false);
    }
    if (c.type == mlvq::NodeType::kFindOrSave) {
      if (n.Has("bits")) c.valueBits = n.GetInRange<unsigned>("bits", 1, 16);
    } else if (c.type == mlvq::NodeType::kSplitChannels) {
      for (const config::Node& o : n.Children("Output")) {
        c.outputs.push_back(o.GetInRange<unsigned>("channels", 1, 1024));
        c.children.push_back(o.Get<std::string>("target"));
      }
      if (c.outputs.empty()) n.Fail("SplitChannels needs at least one <Output channels=\"..\" target=\"..\"/>");
    } else {
      c.children.push_back(n.Get<std::string>("child"));
    }
    if (c.type == mlvq::NodeType::kTransform) {
      c.transform = n.GetEnum<std::string>(
          "transform", {{"ycbcr", "ycbcr"}, {"logluv", "logluv"}, {"identity", "identity"}, {"auto", "auto"}});
    }
    p.nodes.push_back(c);
  }
  if (p.nodes.empty()) element.Fail("the pipeline has no <Node>");
  return p;
}

std::vector<StageConfig> ReadStagesConfig(const config::Node& element) {
  std::vector<StageConfig> stages;
  for (const config::Node& s : element.Children("Stage")) {
    StageConfig c;
    c.where = s;
    c.name = s.Get<std::string>("name", "stage" + std::to_string(stages.size() + 1));
    const std::string texels = s.Get<std::string>("texels", "rest");
    if (texels == "rest" || texels == "all") {
      c.amount = StageConfig::Amount::kRest;
    } else {
      const bool percent = !texels.empty() && texels.back() == '%';
      const std::string_view number = std::string_view(texels).substr(0, texels.size() - (percent ? 1 : 0));
      double value = 0;
      if (!config::ParseValue(number, value).empty() || !(value >= 0)) {
        s.Fail(
            "attribute 'texels' of <Stage>: expected a count (\"100\"), a percentage (\"1.25%\") or \"rest\", got \"" +
            texels + "\"");
      }
      if (percent) {
        if (value > 100) s.Fail("attribute 'texels' of <Stage>: a percentage must be 0..100%");
        c.amount = StageConfig::Amount::kFraction;
        c.fraction = value / 100.0;
      } else {
        if (value != static_cast<double>(static_cast<std::uint64_t>(value))) {
          s.Fail("attribute 'texels' of <Stage>: a count must be a whole number");
        }
        c.amount = StageConfig::Amount::kCount;
        c.count = static_cast<std::uint64_t>(value);
      }
    }
    c.order = s.GetEnum(
        "order",
        {{"sequential", TexelOrder::kSequential}, {"random", TexelOrder::kRandom}, {"halton", TexelOrder::kHalton}},
        TexelOrder::kSequential);
    c.seed = s.Get<std::uint64_t>("seed", 1);
    c.lock = s.Find<bool>("lock");
    if (s.Has("threshold")) c.threshold = s.GetInRange<double>("threshold", -1.0, 1.0);
    for (const config::Node& n : s.Children("Node")) {
      StageNodeOverride o;
      o.where = n;
      o.id = n.Get<std::string>("id");
      o.threshold =
          n.Has("threshold") ? std::optional<double>(n.GetInRange<double>("threshold", -1.0, 1.0)) : std::nullopt;
      o.search = n.Has("search") ? std::optional<SearchMode>(n.GetEnum("search", kSearchModes)) : std::nullopt;
      o.lock = n.Find<bool>("lock");
      o.cache = n.Find<bool>("cache");
      o.orderCache = n.Find<bool>("orderCache");
      c.nodes.push_back(o);
    }
    stages.push_back(c);
  }
  if (stages.empty()) element.Fail("no <Stage> given");
  return stages;
}

bool ComparisonImagesConfig::Wants(std::uint64_t texel) const {
  switch (select) {
    case Select::kAll:
      return true;
    case Select::kEvery:
      return texel % every == 0;
    case Select::kList:
      return std::find(texels.begin(), texels.end(), texel) != texels.end();
  }
  return false;
}

namespace {

// <Materials>: a set compressed into one codeBTF; names unique (the Evaluator selects by name).
std::vector<MaterialSource> ReadMaterials(const config::Node& list) {
  std::vector<MaterialSource> materials;
  for (const config::Node& m : list.Children("Material")) {
    MaterialSource s{m, m.Get<std::string>("name", ""), m.Get<std::string>("file")};
    if (s.path.empty()) m.Fail("attribute 'file' of <Material>: expected an onionBTF path, got \"\"");
    for (const MaterialSource& other : materials) {
      if (!s.name.empty() && s.name == other.name) {
        m.Fail(fmt::format("material name '{}' is used twice (also at line {})", s.name, other.where.Line()));
      }
    }
    materials.push_back(s);
  }
  if (materials.empty()) list.Fail("<Materials> lists no <Material name=\"..\" file=\"..\"/>");
  return materials;
}

ComparisonImagesConfig ReadComparisonImages(const config::Node& e) {
  ComparisonImagesConfig c;
  c.where = e;
  c.directory = e.Get<std::string>("directory");
  if (c.directory.empty()) e.Fail("attribute 'directory' of <ComparisonImages>: expected a folder, got \"\"");
  c.scale = e.GetInRange<double>("scale", 1e-3, 1e6, c.scale);
  const std::string texels = e.Get<std::string>("texels", "all");
  const auto bad = [&] {
    e.Fail(
        "attribute 'texels' of <ComparisonImages>: expected \"all\", \"every N\" (N >= 1) or a list of texel "
        "indices \"0,5,17\", got \"" +
        texels + "\"");
  };
  if (texels == "all") {
    c.select = ComparisonImagesConfig::Select::kAll;
  } else if (texels.rfind("every ", 0) == 0) {
    c.select = ComparisonImagesConfig::Select::kEvery;
    if (!config::ParseValue(std::string_view(texels).substr(6), c.every).empty() || c.every == 0) bad();
  } else {
    c.select = ComparisonImagesConfig::Select::kList;
    c.texels = e.GetList<std::uint64_t>("texels");
    if (c.texels.empty()) bad();
  }
  return c;
}

}  // namespace

CompressorConfig ReadCompressorConfig(const config::Node& element, const std::vector<std::string>& args) {
  CompressorConfig c;
  c.where = element;
  const config::Node onion = element.Child("OnionBTF");
  const config::Node source = onion ? onion.Child("Source") : config::Node();
  const config::Node code = element.Child("CodeBTF");
  const config::Node target = code ? code.Child("Target") : config::Node();
  if (const config::Node list = element.Child("Materials")) {
    if (onion) onion.Fail("give the input as <OnionBTF> or as a <Materials> list, not both");
    c.batch = true;
    c.materials = ReadMaterials(list);
    c.input = c.materials[0].path;
    c.output = target ? target.Text() : (args.size() >= 1 ? args[0] : std::string());
    if (c.output.empty())
      element.Fail("the output codeBTF is needed: <CodeBTF><Target> or compressor CONFIG.xml OUT.codeBTF");
  } else {
    c.input = source ? source.Text() : (args.size() >= 1 ? args[0] : std::string());
    c.output = target ? target.Text() : (args.size() >= 2 ? args[1] : std::string());
    if (c.input.empty() || c.output.empty()) {
      element.Fail(
          "the input onionBTF and the output codeBTF are needed: compressor CONFIG.xml IN.onionBTF OUT.codeBTF");
    }
    c.materials = {{element, "", c.input}};
  }
  if (const config::Node images = element.Child("ComparisonImages")) c.comparisonImages = ReadComparisonImages(images);
  c.device = opencl::DeviceOptionsFromConfig(element.Child("OpenCL"));
  if (const config::Node compute = element.Child("Compute")) {
    c.compute.useOpenCL = compute.GetEnum<bool>("backend", {{"opencl", true}, {"cpu", false}}, true);
    c.compute.minWork = compute.Get<std::uint64_t>("minWork", c.compute.minWork);
  }
  if (const config::Node f = element.Child("Factor")) {
    if (element.Child("Pipeline") || element.Child("Stages")) {
      f.Fail("<Factor> codes the material without a <Pipeline> or <Stages>: give one or the other");
    }
    if (c.batch) f.Fail("<Factor> codes one material; a <Materials> set shares the codebooks of a <Pipeline>");
    FactorConfig factor;
    factor.where = f;
    factor.step = f.GetInRange<double>("step", 1e-6, 1e6, factor.step);
    factor.maxComponents = f.GetInRange<std::uint32_t>("maxComponents", 1, 4096, factor.maxComponents);
    factor.domain = f.Get<std::string>("domain", factor.domain);
    if (factor.domain != "auto" && factor.domain != "identity" && factor.domain != "ycbcr" &&
        factor.domain != "sqrt-ycbcr") {
      f.Fail(fmt::format("attribute 'domain' of <Factor>: '{}', expected auto, identity, ycbcr or sqrt-ycbcr",
                         factor.domain));
    }
    c.factor = factor;
  } else {
    c.pipeline = ReadPipelineConfig(element.RequiredChild("Pipeline"));
    c.stages = ReadStagesConfig(element.RequiredChild("Stages"));
  }
  if (const config::Node memory = element.Child("Memory")) {
    if (memory.Has("budget"))
      c.memoryBudget = memory.GetInRange<config::ByteSize>("budget", {0}, {1ull << 50}, {0}).bytes;
    c.holdInput = memory.GetEnum<bool>("holdInput", {{"auto", true}, {"off", false}}, true);
  }
  if (const config::Node wm = element.Child("WindowManager")) {
    if (const config::Node w = wm.Child("Window")) {
      c.window.size = w.GetInRange<unsigned>("size", 1, 63, c.window.size);
      if (c.window.size % 2 == 0) w.Fail("attribute 'size' of <Window>: must be odd (the texel is the centre)");
      c.window.sigma = w.GetInRange<double>("sigma", 0.05, 100.0, c.window.sigma);
    }
    if (const config::Node cache = wm.Child("Cache")) {
      c.window.cacheBytes = cache.GetInRange<config::ByteSize>("size", {0}, {1ull << 40}, {c.window.cacheBytes}).bytes;
    }
  }
  if (code) {
    if (const config::Node o = code.Child("Options")) {
      c.codeBtf.optimize = o.Get<bool>("optimizeCodebooks", c.codeBtf.optimize);
      c.codeBtf.floatBits = o.GetInRange<unsigned>("floatBits", 1, 16, c.codeBtf.floatBits);
      c.codeBtf.hdrLuminanceBits = o.GetInRange<unsigned>("hdrLuminanceBits", 1, 16, c.codeBtf.hdrLuminanceBits);
      c.codeBtf.huffman = o.GetEnum("huffman",
                                    {{"auto", mlvq::HuffmanMode::kWhenSmaller},
                                     {"off", mlvq::HuffmanMode::kOff},
                                     {"always", mlvq::HuffmanMode::kAlways}},
                                    c.codeBtf.huffman);
      c.codeBtf.refine = o.GetEnum(
          "refine", {{"off", RefineMode::kOff}, {"leaves", RefineMode::kLeaves}, {"all", RefineMode::kLeavesAndScales}},
          c.codeBtf.refine);
    }
  }
  if (const config::Node q = element.Child("Quality")) c.measureQuality = q.Get<bool>("measure", c.measureQuality);
  if (const config::Node st = element.Child("StateBTF")) {
    c.state.target = st.Get<std::string>("target", "");
    c.state.texels = st.Get<std::uint64_t>("texels", c.state.texels);
    c.state.seconds = st.GetInRange<double>("seconds", 0.0, 1e9, c.state.seconds);
  }
  if (const config::Node r = element.Child("RawSize")) {
    c.sourceViews = r.GetInRange<std::uint64_t>("views", 1, 1u << 20);
    c.sourceLights = r.GetInRange<std::uint64_t>("lights", 1, 1u << 20);
  }
  return c;
}

}  // namespace btf::compress
