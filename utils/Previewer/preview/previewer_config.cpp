// Previewer XML -> PreviewerConfig. Every value is range-checked and every unknown element or
// attribute is left unread, so RunContext::FinishConfig() rejects it with file:line.
#include "preview/previewer_config.h"

#include "btfcut/errors.h"

#include <cmath>
#include <filesystem>
#include <string_view>

namespace btf::preview {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<double> Numbers(const config::Node& node, std::string_view attribute, std::size_t count) {
  const std::vector<double> values = node.GetList<double>(attribute);
  if (values.size() != count)
    node.Fail(fmt::format("attribute '{}' of <{}>: '{}' has {} numbers, {} expected", attribute, node.Name(),
                          node.Get<std::string>(attribute), values.size(), count));
  return values;
}

glm::dvec3 Vec3(const config::Node& node, std::string_view attribute, glm::dvec3 fallback) {
  if (!node.Has(attribute)) return fallback;
  const auto v = Numbers(node, attribute, 3);
  return {v[0], v[1], v[2]};
}

// "elevationDeg azimuthDeg", degrees as in the data sets' file names.
geometry::Spherical Direction(const config::Node& node, std::string_view attribute) {
  const auto v = Numbers(node, attribute, 2);
  if (v[0] < 0 || v[0] > 180)
    node.Fail(fmt::format("attribute '{}': elevation {} is outside [0, 180] deg", attribute, v[0]));
  return {v[0] * kDeg, geometry::WrapAzimuth(v[1] * kDeg)};
}

void ReadDataOptions(const config::Node& n, DataSamplerOptions& o) {
  o.file = n.Get<std::string>("file");
  o.spatial = n.GetEnum<SpatialFilter>("spatial",
                                       {{"nearest", SpatialFilter::kNearest}, {"bilinear", SpatialFilter::kBilinear}},
                                       SpatialFilter::kNearest);
  o.foreshortening = n.GetEnum<Foreshortening>(
      "foreshortening", {{"included", Foreshortening::kIncluded}, {"excluded", Foreshortening::kExcluded}},
      Foreshortening::kIncluded);
  if (n.Has("fadeAboveDeg")) {
    const std::string fade = n.Get<std::string>("fadeAboveDeg");
    if (fade != "auto") o.fadeAboveElevation = n.GetInRange<double>("fadeAboveDeg", 1.0, 90.0) * kDeg;
  }
  o.memoryBudget = n.Get<config::ByteSize>("memory", config::ByteSize{o.memoryBudget}).bytes;
}

TextureInfo ReadTexture(const config::Node& n) {
  return {n.GetInRange<int>("textureWidth", 1, 16384, 256), n.GetInRange<int>("textureHeight", 1, 16384, 256)};
}

// The Evaluator's modes (thesis 6.4) under the names the configs use.
eval::Interpolation ReadInterpolation(const config::Node& n) {
  return n.GetEnum<eval::Interpolation>("interpolation",
                                        {{"nearest", eval::Interpolation::kNearest},
                                         {"4d", eval::Interpolation::kAngular4D},
                                         {"6d", eval::Interpolation::kFull6D}},
                                        eval::Interpolation::kAngular4D);
}

eval::Backend ReadBackend(const config::Node& n) {
  return n.GetEnum<eval::Backend>(
      "backend", {{"auto", eval::Backend::kAuto}, {"opencl", eval::Backend::kOpenCL}, {"cpu", eval::Backend::kCpu}},
      eval::Backend::kAuto);
}

SamplerConfig ParseSampler(const config::Node& n) {
  const std::string type = n.GetEnum<std::string>(
      "type",
      {{"tempBTF", "tempBTF"}, {"onionBTF", "onionBTF"}, {"debug", "debug"}, {"dump", "dump"}, {"codeBTF", "codeBTF"}});
  if (type == "tempBTF") {
    TempBtfSamplerOptions o;
    ReadDataOptions(n, o);
    o.directions = n.GetEnum<DirectionFilter>(
        "directions", {{"nearest", DirectionFilter::kNearest}, {"shepard", DirectionFilter::kShepard}},
        DirectionFilter::kNearest);
    o.neighbours = n.GetInRange<int>("neighbours", 1, DirectionSet::kMaxNeighbours, 3);
    return o;
  }
  if (type == "onionBTF") {
    OnionBtfSamplerOptions o;
    ReadDataOptions(n, o);
    o.angular = n.GetEnum<OnionFilter>("angular",
                                       {{"nearest", OnionFilter::kNearest}, {"multilinear", OnionFilter::kMultilinear}},
                                       OnionFilter::kMultilinear);
    return o;
  }
  if (type == "debug") {
    DebugSamplerOptions o;
    o.mode = n.GetEnum<DebugMode>("mode", {{"texture", DebugMode::kTexture},
                                           {"normal", DebugMode::kNormal},
                                           {"view", DebugMode::kView},
                                           {"light", DebugMode::kLight},
                                           {"elevations", DebugMode::kElevations},
                                           {"onion", DebugMode::kOnion},
                                           {"lambert", DebugMode::kLambert},
                                           {"checker", DebugMode::kChecker}});
    o.texture = ReadTexture(n);
    o.checkerSize = n.GetInRange<int>("checkerSize", 1, 4096, 8);
    return o;
  }
  if (type == "dump") {
    DumpSamplerOptions o;
    o.file = n.Get<std::string>("file");
    o.texture = ReadTexture(n);
    return o;
  }
  CodeBtfSamplerOptions o;
  o.file = n.Get<std::string>("file");
  o.interpolation = ReadInterpolation(n);
  o.backend = ReadBackend(n);
  o.platform = n.Get<std::string>("platform", "");
  o.device = n.Get<std::string>("device", "");
  // A material of a set (codeBTF version 3): by name or by index, default the first.
  o.materialName = n.Get<std::string>("material", "");
  o.materialIndex = n.GetInRange<std::uint32_t>("materialIndex", 0, 4095, 0);
  if (n.Has("material") && n.Has("materialIndex"))
    n.Fail("give the codeBTF's material by name (material) or by materialIndex, not both");
  if (n.Has("material") && o.materialName.empty())
    n.Fail("attribute 'material' of <Sampler>: expected a material name, got \"\"");
  o.foreshortening = n.GetEnum<Foreshortening>(
      "foreshortening", {{"included", Foreshortening::kIncluded}, {"excluded", Foreshortening::kExcluded}},
      Foreshortening::kIncluded);
  if (n.Has("fadeAboveDeg")) {
    const std::string fade = n.Get<std::string>("fadeAboveDeg");
    if (fade != "auto") o.fadeAboveElevation = n.GetInRange<double>("fadeAboveDeg", 1.0, 90.0) * kDeg;
  }
  return o;
}

Camera ParseCamera(const config::Node& n, int index) {
  Camera c;
  c.label = n.Get<std::string>("label", fmt::format("camera {}", index));
  c.position = Vec3(n, "position", c.position);
  c.target = Vec3(n, "target", c.target);
  c.up = Vec3(n, "up", c.up);
  c.fovDeg = n.GetInRange<double>("fovDeg", 1.0, 170.0, c.fovDeg);
  const glm::dvec3 f = c.target - c.position;
  const glm::dvec3 side{f.y * c.up.z - f.z * c.up.y, f.z * c.up.x - f.x * c.up.z, f.x * c.up.y - f.y * c.up.x};
  if (side.x * side.x + side.y * side.y + side.z * side.z < 1e-18)
    n.Fail("the camera's target must differ from its position and its up vector must not be parallel to the view");
  return c;
}

Lighting ParseLighting(const config::Node& n, int index) {
  Lighting l;
  l.label = n.Get<std::string>("label", fmt::format("lighting {}", index));
  for (const config::Node& d : n.Children("Directional")) {
    DirectionalLight light;
    light.direction = Direction(d, "direction");
    light.irradiance = d.GetInRange<double>("irradiance", 0.0, 1e9, 1.0);
    light.color = Vec3(d, "color", light.color);
    l.directional.push_back(light);
  }
  if (const config::Node e = n.Child("Environment")) {
    EnvironmentLight env;
    env.file = e.Get<std::string>("file", "");
    if (env.file.empty()) {
      env.generate = e.GetEnum<std::string>("generate", {{"constant", "constant"}, {"sky", "sky"}});
      env.generateWidth = e.GetInRange<int>("width", 2, 8192, env.generateWidth);
      env.generateHeight = e.GetInRange<int>("height", 1, 4096, env.generateHeight);
    }
    env.lights = e.GetInRange<int>("lights", 1, 65536, env.lights);
    env.scale = e.GetInRange<double>("scale", 0.0, 1e9, env.scale);
    env.rotationDeg = e.GetInRange<double>("rotationDeg", -360.0, 360.0, env.rotationDeg);
    l.environment = env;
  }
  if (l.directional.empty() && !l.environment) n.Fail("a <Lighting> needs a <Directional> or an <Environment> light");
  return l;
}

}  // namespace

Scene ParseScene(const config::Node& n) {
  Scene s;
  s.width = n.GetInRange<int>("width", 1, 16384, s.width);
  s.height = n.GetInRange<int>("height", 1, 16384, s.height);
  int i = 0;
  for (const config::Node& c : n.Children("Camera")) s.cameras.push_back(ParseCamera(c, i++));
  if (s.cameras.empty()) n.Fail("a <Scene> needs at least one <Camera>");
  const config::Node o = n.RequiredChild("Object");
  s.object.type = o.GetEnum<ObjectType>("type", {{"plane", ObjectType::kPlane},
                                                 {"sphere", ObjectType::kSphere},
                                                 {"cylinder", ObjectType::kCylinder},
                                                 {"mesh", ObjectType::kMesh}});
  if (s.object.type == ObjectType::kMesh) {
    // Relative to the file the element came from, so a scene and its mesh travel together.
    const std::filesystem::path file = o.Get<std::string>("file");
    s.object.file =
        file.is_absolute() ? file.string() : (std::filesystem::path(o.File()).parent_path() / file).string();
  } else if (s.object.type == ObjectType::kPlane) {
    s.object.size = o.GetInRange<double>("size", 1e-6, 1e6, s.object.size);
    s.object.tiltDeg = o.GetInRange<double>("tiltDeg", -89.0, 89.0, s.object.tiltDeg);
  } else {
    s.object.radius = o.GetInRange<double>("radius", 1e-6, 1e6, s.object.radius);
    if (s.object.type == ObjectType::kCylinder)
      s.object.height = o.GetInRange<double>("height", 1e-6, 1e6, s.object.height);
    s.object.segments = o.GetInRange<int>("segments", 3, 16384, s.object.segments);
  }
  if (const config::Node m = n.Child("Mapping")) {
    s.mapping.tilesU = m.GetInRange<double>("tilesU", 1e-6, 1e6, s.mapping.tilesU);
    s.mapping.tilesV = m.GetInRange<double>("tilesV", 1e-6, 1e6, s.mapping.tilesV);
    s.mapping.offsetU = m.GetInRange<double>("offsetU", -1e6, 1e6, s.mapping.offsetU);
    s.mapping.offsetV = m.GetInRange<double>("offsetV", -1e6, 1e6, s.mapping.offsetV);
    s.mapping.orientation = m.GetEnum<TextureOrientation>(
        "orientation", {{"image", TextureOrientation::kImage}, {"frame", TextureOrientation::kFrame}},
        TextureOrientation::kImage);
    s.mapping.tiling = m.GetEnum<Tiling>(
        "tiling", {{"repeat", Tiling::kRepeat}, {"clamp", Tiling::kClamp}, {"once", Tiling::kOnce}}, Tiling::kRepeat);
  }
  i = 0;
  for (const config::Node& l : n.Children("Lighting")) s.lightings.push_back(ParseLighting(l, i++));
  if (s.lightings.empty()) n.Fail("a <Scene> needs at least one <Lighting>");
  return s;
}

SamplerConfig ParseSamplerConfig(const config::Node& sampler) { return ParseSampler(sampler); }

PreviewerConfig ParsePreviewerConfig(const config::Node& n) {
  PreviewerConfig c;
  if (const config::Node q = n.Child("Quality")) {
    QualityConfig quality;
    quality.reference = q.Get<std::string>("reference");
    quality.test = q.Get<std::string>("test");
    quality.dynamicRange = q.GetInRange<double>("dynamicRange", 1e-12, 1e12, 1.0);
    quality.difference = q.Get<std::string>("difference", "");
    quality.differenceScale = q.GetInRange<float>("differenceScale", 1e-6f, 1e6f, 4.0f);
    c.quality = quality;
    return c;
  }
  if (const config::Node cmp = n.Child("Compare")) {
    CompareConfig compare;
    compare.original = cmp.Get<std::string>("original");
    compare.compressed = cmp.Get<std::string>("compressed");
    compare.outDir = cmp.Get<std::string>("outDir");
    compare.interpolation = ReadInterpolation(cmp);
    compare.backend = ReadBackend(cmp);
    compare.exposure = cmp.GetInRange<double>("exposure", -64.0, 64.0, 0.0);
    compare.differenceScale = cmp.GetInRange<float>("differenceScale", 1e-6f, 1e6f, 4.0f);
    compare.columns = cmp.GetInRange<int>("columns", 0, 4096, 0);
    for (const config::Node& sc : cmp.Children("Scene")) compare.scenes.push_back(ParseScene(sc));
    if (compare.scenes.empty()) cmp.Fail("<Compare> needs at least one <Scene>");
    for (const Scene& sc : compare.scenes)
      if (sc.width != compare.scenes.front().width || sc.height != compare.scenes.front().height)
        cmp.Fail("every <Scene> of a <Compare> must have the same width and height (their sub-images are tiled)");
    if (const config::Node rn = n.Child("Render")) {
      c.render.threads = rn.GetInRange<int>("threads", 1, 256, c.render.threads);
      c.render.batch = rn.GetInRange<std::uint64_t>("batch", 1, 1u << 24, c.render.batch);
    }
    c.compare = compare;
    return c;
  }
  c.sampler = ParseSampler(n.RequiredChild("Sampler"));
  const config::Node r = n.RequiredChild("Rasterizer");
  const std::string type = r.GetEnum<std::string>(
      "type", {{"scene", "scene"}, {"pattern", "pattern"}, {"file", "file"}, {"opengl", "opengl"}});
  if (type == "scene") {
    c.rasterizer = ParseScene(r.RequiredChild("Scene"));
  } else if (type == "pattern") {
    const std::string kind = r.GetEnum<std::string>("kind", {{"texels", "texels"}, {"angular", "angular"}});
    if (kind == "texels") {
      TexelsPattern p;
      for (const config::Node& d : r.Children("Directions"))
        p.pairs.push_back({Direction(d, "view"), Direction(d, "light")});
      if (p.pairs.empty()) r.Fail("a texels pattern needs at least one <Directions view=\"el az\" light=\"el az\"/>");
      c.rasterizer = p;
    } else {
      AngularPattern p;
      p.file = r.Get<std::string>("file");
      p.cellSize = r.GetInRange<int>("cellSize", 1, 64, p.cellSize);
      for (const config::Node& t : r.Children("Texel"))
        p.texels.push_back({t.GetInRange<int>("x", 0, 16383), t.GetInRange<int>("y", 0, 16383)});
      if (p.texels.empty()) r.Fail("an angular pattern needs at least one <Texel x=\"..\" y=\"..\"/>");
      c.rasterizer = p;
    }
  } else if (type == "file") {
    c.rasterizer = FileRasterConfig{r.Get<std::string>("file")};
  } else {
    c.rasterizer = OpenGlSceneConfig{ParseScene(r.RequiredChild("Scene"))};
  }
  const config::Node o = n.RequiredChild("Output");
  c.output.png = o.Get<std::string>("png", "");
  c.output.exr = o.Get<std::string>("exr", "");
  c.output.exposure = o.GetInRange<double>("exposure", -64.0, 64.0, 0.0);
  c.output.columns = o.GetInRange<int>("columns", 0, 4096, 0);
  if (c.output.png.empty() && c.output.exr.empty() && !std::holds_alternative<DumpSamplerOptions>(c.sampler))
    o.Fail("<Output> needs png=\"...\" and/or exr=\"...\"");
  if (const config::Node rn = n.Child("Render")) {
    c.render.threads = rn.GetInRange<int>("threads", 1, 256, c.render.threads);
    c.render.batch = rn.GetInRange<std::uint64_t>("batch", 1, 1u << 24, c.render.batch);
  }
  return c;
}

}  // namespace btf::preview
