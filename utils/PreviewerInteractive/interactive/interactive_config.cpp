// <PreviewerInteractive> -> InteractiveConfig. The sampler and scene go through the Previewer's own
// parsers, so one element means the same in both tools; unread attributes fail in FinishConfig().
#include "interactive/interactive_config.h"

namespace btf::preview {

InteractiveConfig ParseInteractiveConfig(const config::Node& n) {
  InteractiveConfig c;
  c.sampler = ParseSamplerConfig(n.RequiredChild("Sampler"));
  c.scene = ParseScene(n.RequiredChild("Scene"));
  if (const config::Node v = n.Child("View")) {
    c.view.lighting = v.GetEnum<LightingMode>(
        "lighting", {{"directional", LightingMode::kDirectional}, {"environment", LightingMode::kEnvironment}},
        c.view.lighting);
    c.view.interpolation = v.GetEnum<Interpolation>(
        "interpolation", {{"4D", Interpolation::k4D}, {"6D", Interpolation::k6D}}, c.view.interpolation);
    c.view.exposure = v.GetInRange<double>("exposure", -64.0, 64.0, c.view.exposure);
    c.view.threads = v.GetInRange<int>("threads", 1, 256, c.view.threads);
    c.view.orbitDegPerFrame = v.GetInRange<double>("orbitDegPerFrame", -180.0, 180.0, c.view.orbitDegPerFrame);
  }
  bool environment = false;
  for (const Lighting& l : c.scene.lightings) environment = environment || l.environment.has_value();
  if (c.view.lighting == LightingMode::kEnvironment && !environment)
    n.RequiredChild("View").Fail("lighting=\"environment\" needs a <Lighting> with an <Environment> in the scene");
  return c;
}

}  // namespace btf::preview
