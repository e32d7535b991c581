// previewer_int: GLFW window, orbit camera (left drag, scroll), movable light (arrow keys or right
// drag), L: directional/environment, I: 4D/6D, Esc: quit; evaluations/s in the window title.
#include "interactive/viewer.h"

#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/evaluator.h"
#include "btfcut/image/image_file.h"
#include "btfcut/log.h"
#include "preview/opengl_rasterizer.h"
#include "preview/output.h"
#include "preview/previewer.h"
#include "rasterizer_gl/gl_context.h"
#include "rasterizer_gl/program.h"

// epoxy first: GLFW's header includes the system GL header unless a loader's came before.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace btf::preview {
namespace {

constexpr double kDeg = geometry::kPi / 180.0;

// The camera as spherical coordinates about its target, so dragging orbits without drift.
struct Orbit {
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 0, 1};
  double distance = 3.0, azimuth = 0.0, elevation = 0.5;  // elevation above the xy plane
  double fovDeg = 40.0;
  std::string label;

  static Orbit From(const Camera& c) {
    Orbit o;
    o.target = c.target;
    o.up = c.up;
    o.fovDeg = c.fovDeg;
    o.label = c.label;
    const glm::dvec3 d = c.position - c.target;
    o.distance = glm::length(d);
    o.azimuth = std::atan2(d.y, d.x);
    o.elevation = std::asin(std::clamp(d.z / o.distance, -1.0, 1.0));
    return o;
  }
  Camera ToCamera() const {
    const glm::dvec3 d{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                       std::sin(elevation)};
    return {label, target + distance * d, target, up, fovDeg};
  }
};

struct Input {
  Orbit orbit;
  geometry::Spherical light{45 * kDeg, 200 * kDeg};
  LightingMode lighting = LightingMode::kDirectional;
  Interpolation interpolation = Interpolation::k6D;
  bool cameraDirty = true, lightDirty = true, samplerDirty = true;
  bool environmentAvailable = false;
  int dragButton = -1;
  double lastX = 0, lastY = 0;
};

Input& InputOf(GLFWwindow* window) { return *static_cast<Input*>(glfwGetWindowUserPointer(window)); }

void MoveLight(Input& in, double dElevation, double dAzimuth) {
  in.light.elevation = std::clamp(in.light.elevation + dElevation, 0.0, 89.0 * kDeg);
  in.light.azimuth = geometry::WrapAzimuth(in.light.azimuth + dAzimuth);
  in.lightDirty = true;
}

void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action == GLFW_RELEASE) return;
  Input& in = InputOf(window);
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    case GLFW_KEY_UP:
      MoveLight(in, -5 * kDeg, 0);
      break;
    case GLFW_KEY_DOWN:
      MoveLight(in, 5 * kDeg, 0);
      break;
    case GLFW_KEY_LEFT:
      MoveLight(in, 0, -10 * kDeg);
      break;
    case GLFW_KEY_RIGHT:
      MoveLight(in, 0, 10 * kDeg);
      break;
    case GLFW_KEY_L:
      if (action == GLFW_PRESS && in.environmentAvailable) {
        in.lighting =
            in.lighting == LightingMode::kDirectional ? LightingMode::kEnvironment : LightingMode::kDirectional;
        in.lightDirty = true;
      }
      break;
    case GLFW_KEY_I:
      if (action == GLFW_PRESS) {
        in.interpolation = in.interpolation == Interpolation::k4D ? Interpolation::k6D : Interpolation::k4D;
        in.samplerDirty = true;
      }
      break;
    default:
      break;
  }
}

void OnMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  Input& in = InputOf(window);
  if (action == GLFW_PRESS) {
    in.dragButton = button;
    glfwGetCursorPos(window, &in.lastX, &in.lastY);
  } else if (button == in.dragButton) {
    in.dragButton = -1;
  }
}

void OnCursor(GLFWwindow* window, double x, double y) {
  Input& in = InputOf(window);
  const double dx = x - in.lastX, dy = y - in.lastY;
  in.lastX = x;
  in.lastY = y;
  if (in.dragButton == GLFW_MOUSE_BUTTON_LEFT) {
    in.orbit.azimuth -= dx * 0.5 * kDeg;
    in.orbit.elevation = std::clamp(in.orbit.elevation + dy * 0.5 * kDeg, -85 * kDeg, 85 * kDeg);
    in.cameraDirty = true;
  } else if (in.dragButton == GLFW_MOUSE_BUTTON_RIGHT) {
    MoveLight(in, dy * 0.5 * kDeg, dx * 0.5 * kDeg);
  }
}

void OnScroll(GLFWwindow* window, double /*dx*/, double dy) {
  Input& in = InputOf(window);
  in.orbit.distance = std::clamp(in.orbit.distance * std::pow(0.9, dy), 1e-3, 1e6);
  in.cameraDirty = true;
}

// 4D/6D: the data samplers' spatial filter (nearest texel vs bilinear), or the Evaluator's mode for
// a codeBTF sampler; both are fixed at construction, so keep one sampler per mode, built on first
// use. The requires-clause picks whatever option a sampler type has, nothing else is assumed.
SamplerConfig WithInterpolation(SamplerConfig config, Interpolation interpolation) {
  const bool full = interpolation == Interpolation::k6D;
  std::visit(
      [&](auto& o) {
        if constexpr (requires { o.spatial = SpatialFilter::kBilinear; })
          o.spatial = full ? SpatialFilter::kBilinear : SpatialFilter::kNearest;
        if constexpr (requires { o.interpolation = eval::Interpolation::kFull6D; })
          o.interpolation = full ? eval::Interpolation::kFull6D : eval::Interpolation::kAngular4D;
      },
      config);
  return config;
}

class Samplers {
 public:
  explicit Samplers(const InteractiveConfig& config) : config_(config) {}
  Sampler& For(Interpolation interpolation) {
    auto& slot = data_[interpolation == Interpolation::k6D ? 1 : 0];
    if (!slot) slot = MakeSampler(WithInterpolation(config_.sampler, interpolation));
    return *slot;
  }

 private:
  const InteractiveConfig& config_;
  std::array<std::unique_ptr<Sampler>, 2> data_;
};

Lighting CurrentLighting(const Scene& scene, const Input& in) {
  if (in.lighting == LightingMode::kEnvironment) {
    for (const Lighting& l : scene.lightings)
      if (l.environment) return {l.label, {}, l.environment};
  }
  Lighting l;
  l.label = "directional";
  DirectionalLight d;
  for (const Lighting& s : scene.lightings)
    if (!s.directional.empty()) {
      d = s.directional.front();
      break;
    }
  d.direction = in.light;
  l.directional.push_back(d);
  return l;
}

// Tone map exactly as the Previewer's PNG (output.cpp), into RGB for the texture.
void ToneMapRgb(const RenderResult& r, double exposure, std::vector<std::uint8_t>& rgb) {
  const std::size_t pixels = static_cast<std::size_t>(r.width) * r.height;
  const std::size_t channels = r.channelNames.size();
  const std::vector<float>& linear = r.subImages.front().pixels;
  rgb.resize(pixels * 3);
  for (std::size_t p = 0; p < pixels; ++p) {
    const float* v = linear.data() + p * channels;
    if (channels == 3) {
      for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = ToneMap(v[c], exposure);
    } else {
      float sum = 0.0f;
      for (std::size_t c = 0; c < channels; ++c) sum += v[c];
      rgb[p * 3] = rgb[p * 3 + 1] = rgb[p * 3 + 2] = ToneMap(sum / static_cast<float>(channels), exposure);
    }
  }
}

void WriteScreenshot(const std::string& path, int width, int height) {
  std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(width) * height * 3), image(bottomUp.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
  gl::CheckGl("reading the screenshot");
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(bottomUp.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                image.data() + static_cast<std::size_t>(y) * row);
  image::Write(path, width, height, 3, image::PixelType::kU8, std::as_bytes(std::span(image)));
}

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

ViewerStats RunViewer(const InteractiveConfig& config, const ScriptOptions& script) {
  const Scene& scene = config.scene;
  Input in;
  in.orbit = Orbit::From(scene.cameras.front());
  in.lighting = config.view.lighting;
  in.interpolation = config.view.interpolation;
  for (const Lighting& l : scene.lightings) {
    in.environmentAvailable = in.environmentAvailable || l.environment.has_value();
    if (!l.directional.empty() && in.lightDirty) {
      in.light = l.directional.front().direction;
      in.lightDirty = false;
    }
  }
  in.lightDirty = true;

  Samplers samplers(config);
  Sampler* sampler = &samplers.For(in.interpolation);
  gl::Context context({scene.width, scene.height, true, "previewer_int"});
  glfwSetWindowUserPointer(context.Window(), &in);
  glfwSetKeyCallback(context.Window(), OnKey);
  glfwSetMouseButtonCallback(context.Window(), OnMouseButton);
  glfwSetCursorPosCallback(context.Window(), OnCursor);
  glfwSetScrollCallback(context.Window(), OnScroll);
  glfwSwapInterval(0);  // measure evaluation, not the display's refresh

  Scene view = scene;
  view.cameras = {in.orbit.ToCamera()};
  view.lightings = {CurrentLighting(scene, in)};
  OpenGlRasterizer rasterizer(view, sampler->Info().texture, &context);
  ViewerStats stats;
  stats.driver = context.Description();
  log::Info("previewer_int: {}x{}, OpenGL {}, {} triangles, sampler {}", scene.width, scene.height, stats.driver,
            rasterizer.TriangleCount(), sampler->Describe());

  {
    const gl::Program quad("quad.vert", "quad.frag");
    GLuint vertexArray = 0, texture = 0;
    glGenVertexArrays(1, &vertexArray);  // core profile draws need one, even without attributes
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    RenderOptions renderOptions;
    renderOptions.threads = config.view.threads;
    renderOptions.progress = false;  // the window title shows the rate; a log line per frame would not help
    std::vector<std::uint8_t> rgb;
    double frameSum = 0, rasterSum = 0, sampleSum = 0;
    std::uint64_t evaluations = 0;
    auto titleTime = std::chrono::steady_clock::now();
    for (int frame = 0; !glfwWindowShouldClose(context.Window()) && (script.frames <= 0 || frame < script.frames);
         ++frame) {
      const auto frameStart = std::chrono::steady_clock::now();
      glfwPollEvents();
      if (frame > 0 && config.view.orbitDegPerFrame != 0.0) {
        in.orbit.azimuth += config.view.orbitDegPerFrame * kDeg;
        in.cameraDirty = true;
      }
      if (in.samplerDirty) sampler = &samplers.For(in.interpolation);
      if (in.cameraDirty) rasterizer.SetCamera(0, in.orbit.ToCamera());
      if (in.lightDirty) rasterizer.SetLighting(0, CurrentLighting(scene, in));
      in.cameraDirty = in.lightDirty = in.samplerDirty = false;

      const double castBefore = rasterizer.CastSeconds();
      const RenderResult result = Render(rasterizer, *sampler, renderOptions);
      ToneMapRgb(result, config.view.exposure, rgb);
      // PoCL offers no cl_khr_gl_sharing, so the evaluated image comes through host memory; with
      // sharing, the Evaluator's image kernel would write this texture directly (clEnqueueAcquireGLObjects).
      glBindTexture(GL_TEXTURE_2D, texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, result.width, result.height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
      int fbWidth = 0, fbHeight = 0;
      glfwGetFramebufferSize(context.Window(), &fbWidth, &fbHeight);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fbWidth, fbHeight);
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_CULL_FACE);
      quad.Use();
      glUniform1i(quad.Uniform("uImage"), 0);
      glActiveTexture(GL_TEXTURE0);
      glBindVertexArray(vertexArray);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      gl::CheckGl("drawing the frame");
      const bool last = script.frames > 0 && frame + 1 == script.frames;
      if (last && !script.screenshot.empty()) WriteScreenshot(script.screenshot, fbWidth, fbHeight);
      glfwSwapBuffers(context.Window());

      const double frameSeconds = Since(frameStart);
      ++stats.frames;
      frameSum += frameSeconds;
      rasterSum += rasterizer.CastSeconds() - castBefore;
      sampleSum += result.stats.sampleSeconds;
      evaluations += result.stats.evaluations;
      stats.evaluationsPerFrame = result.stats.evaluations;
      if (Since(titleTime) > 0.5 || last) {
        titleTime = std::chrono::steady_clock::now();
        const std::string title =
            fmt::format("previewer_int | {} | {} | {} | {:.2f} Mevals/s | {:.0f} ms/frame", sampler->Describe(),
                        in.lighting == LightingMode::kEnvironment ? "environment" : "directional",
                        in.interpolation == Interpolation::k6D ? "6D" : "4D",
                        result.stats.EvaluationsPerSecond() * 1e-6, frameSeconds * 1e3);
        glfwSetWindowTitle(context.Window(), title.c_str());
        log::Debug("{}", title);
      }
    }
    glDeleteTextures(1, &texture);
    glDeleteVertexArrays(1, &vertexArray);
    if (stats.frames > 0) {
      stats.meanFrameSeconds = frameSum / stats.frames;
      stats.meanRasterSeconds = rasterSum / stats.frames;
      stats.meanSampleSeconds = sampleSum / stats.frames;
      stats.evaluationsPerSecond = sampleSum > 0 ? static_cast<double>(evaluations) / sampleSum : 0.0;
    }
  }
  stats.sampler = sampler->Describe();
  return stats;
}

int InteractiveMain(int argc, char** argv) {
  cli::Tool tool(cli::ToolSpec{
      .name = "previewer_int",
      .summary =
          "Interactive BTF previewer: orbit (left drag, scroll), light (arrows, right drag), L lighting, I 4D/6D, Esc.",
      .arguments = "[ARGS] (as the config uses them: BTFCUT_ARG1, ...)",
      .configElement = "PreviewerInteractive",
      .usesOpenCL = false,  // a codeBTF <Sampler> names its platform and device itself
  });
  ScriptOptions script;
  tool.App()
      .add_option("--frames", script.frames, "close after N frames (scripted runs); 0: until the window closes")
      ->check(CLI::NonNegativeNumber);
  tool.App().add_option("--screenshot", script.screenshot, "write the last frame as PNG (needs --frames)");
  return tool.Run(argc, argv, [&](cli::RunContext& context) {
    const InteractiveConfig config = ParseInteractiveConfig(context.ToolConfig());
    context.FinishConfig();
    if (!script.screenshot.empty() && script.frames <= 0) throw UsageError("--screenshot needs --frames N");
    const ViewerStats s = RunViewer(config, script);
    log::Info(
        "{} frames, {:.1f} ms/frame (G-buffer {:.1f} ms, sampling {:.1f} ms), {:.3g} evaluations/s, {} per frame, {}",
        s.frames, s.meanFrameSeconds * 1e3, s.meanRasterSeconds * 1e3, s.meanSampleSeconds * 1e3,
        s.evaluationsPerSecond, s.evaluationsPerFrame, s.sampler);
    cli::Report& report = context.GetReport();
    report.Set("viewer.frames", s.frames);
    report.Set("viewer.meanFrameSeconds", s.meanFrameSeconds);
    report.Set("viewer.meanRasterSeconds", s.meanRasterSeconds);
    report.Set("viewer.meanSampleSeconds", s.meanSampleSeconds);
    report.Set("viewer.evaluationsPerSecond", s.evaluationsPerSecond);
    report.Set("viewer.evaluationsPerFrame", s.evaluationsPerFrame);
    report.Set("viewer.driver", s.driver);
    report.Set("viewer.sampler", s.sampler);
    if (!script.screenshot.empty()) report.Set("output.png", script.screenshot);
  });
}

}  // namespace btf::preview
