// Shared helpers of the synthesizer tests: tiny materials and fresh scratch folders.
// Materials are built in code so that each test states exactly which effect it switches on.
#pragma once

#include "synth/material.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace btf::synth::test {

inline std::filesystem::path FreshDir(const std::string& name) {
  const char* env = std::getenv("BTFCUT_TEMP_DIR");
  const std::filesystem::path base = env ? std::filesystem::path(env) : std::filesystem::path(::testing::TempDir());
  const std::filesystem::path dir = base / "synthesizer" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

// Constant grey diffuse, flat, no specular; `views` x `lights` small rings.
inline Material Tiny(int size = 8, int channels = 3) {
  Material m = DefaultMaterial(size, size, channels);
  m.albedo.colorA.assign(channels, 0.8f);
  m.albedo.colorB = m.albedo.colorA;
  m.views = MakeDirections({{0, 1, 0}, {30, 2, 0}});
  m.lights = MakeDirections({{0, 1, 0}, {45, 3, 0}});
  return m;
}

inline Direction Deg(double elevation, double azimuth) { return {Radians(elevation), Radians(azimuth)}; }

}  // namespace btf::synth::test
