"""The plugin's render of a plane under one directional light against the Previewer's image of the
same camera, mapping and light (docs/mitsuba.md, "Tests"), in scalar_rgb (4D) and llvm_ad_rgb (6D).

Both images sample each pixel at its centre once (Mitsuba: stratified sampler, 1 sample, no
jitter), which is the converged image for a pinhole camera and a delta light: the direct
integrator's only remaining randomness is the pixel position. So any difference is the plugin's:
frame, texture orientation, cosine rule, or the ray set-up's float rounding (Mitsuba in float, the
Previewer in double), which moves texel edges by a few pixels."""

import json
import math
import os
import unittest

import drjit as dr
import mitsuba as mi
import numpy as np

import btfcut.mitsuba
import btfcut_test_support as support

SIZE = 64
CAMERA = {"position": (0.3, -2.4, 2.0), "target": (0.0, 0.1, 0.0), "up": (0, 0, 1), "fov_deg": 40.0}
TILT_DEG = 15.0
TILES = 2
# Elevation from +z, azimuth from +x, towards the light: one well above the horizon, one grazing
# (above the 75-degree fade on most of the plane, so that the Previewer's fade is compared too).
LIGHT_DEG = (50.0, 235.0)
GRAZING_LIGHT_DEG = (80.0, 0.0)  # about 80 degrees from the tilted normal
# MSSIM of the two linear images (dynamic range 1; the material's values stay below it). The issue
# asks >= 0.98 at converged spp. Measured when written: MSSIM 1 - 1e-12, linear RMSE 7e-8 (float
# against double ray set-up). Flipping the texture's v gives MSSIM 0.77 (4D) / 0.60 (6D), a second
# cosine 0.965 / 0.962, no horizon fade under the grazing light 0.904: each fails. The RMSE bound
# leaves room for a few pixels at texel edges.
MIN_MSSIM = 0.98
MAX_LINEAR_RMSE = 1e-3


def previewer_image(workdir, interpolation, light_deg):
    scene = f"""<?xml version="1.0" encoding="UTF-8"?>
<BTFCut version="1.0"><Previewer>
  <Sampler type="codeBTF" file="{support.LDR}" interpolation="{interpolation}" backend="cpu" fadeAboveDeg="75"/>
  <Rasterizer type="scene">
    <Scene width="{SIZE}" height="{SIZE}">
      <Camera position="{' '.join(map(str, CAMERA['position']))}" target="{' '.join(map(str, CAMERA['target']))}"
              up="{' '.join(map(str, CAMERA['up']))}" fovDeg="{CAMERA['fov_deg']}"/>
      <Object type="plane" size="2" tiltDeg="{TILT_DEG}"/>
      <Mapping tilesU="{TILES}" tilesV="{TILES}" tiling="repeat"/>
      <Lighting><Directional direction="{light_deg[0]} {light_deg[1]}" irradiance="1"/></Lighting>
    </Scene>
  </Rasterizer>
  <Output exr="{workdir}/previewer.exr" exposure="0" columns="1"/>
  <Render threads="2" batch="65536"/>
</Previewer></BTFCut>"""
    config = os.path.join(workdir, "previewer.xml")
    with open(config, "w") as f:
        f.write(scene)
    support.run_tool([os.path.join(support.BIN_DIR, "previewer"), config, "--quiet"], check=True)
    return os.path.join(workdir, "previewer.exr")


def mitsuba_scene(interpolation, light_deg):
    e, a = (math.radians(x) for x in light_deg)
    towards = [math.cos(a) * math.sin(e), math.sin(a) * math.sin(e), math.cos(e)]
    T = mi.ScalarTransform4f
    return {
        "type": "scene",
        "integrator": {"type": "direct", "emitter_samples": 1, "bsdf_samples": 0},
        "sensor": {
            "type": "perspective", "fov": CAMERA["fov_deg"], "fov_axis": "y",
            "to_world": T().look_at(origin=CAMERA["position"], target=CAMERA["target"], up=CAMERA["up"]),
            "film": {"type": "hdrfilm", "width": SIZE, "height": SIZE, "pixel_format": "rgb",
                     "rfilter": {"type": "box"}},
            "sampler": {"type": "stratified", "sample_count": 1, "jitter": False},
        },
        "plane": {"type": "rectangle", "to_world": T().rotate([1, 0, 0], TILT_DEG),
                  "bsdf": {"type": "btfcut", "filename": support.LDR, "interpolation": interpolation,
                           "uv_scale": TILES, "backend": "cpu"}},
        "light": {"type": "directional", "direction": [-c for c in towards], "irradiance": 1.0},
    }


def mssim(workdir, reference, test):
    report = os.path.join(workdir, "quality.json")
    config = os.path.join(support.DATA_DIR, "configs", "previewer_quality.xml")
    support.run_tool([os.path.join(support.BIN_DIR, "previewer"), config, reference, test,
                    os.path.join(workdir, "difference.png"), "--report", report, "--quiet"], check=True)
    with open(report) as f:
        return json.load(f)


class PlaneAgainstPreviewer(unittest.TestCase):
    def render_and_compare(self, variant, interpolation, light_deg):
        workdir = support.temp_dir(f"mitsuba-plane-{variant}")
        mi.set_variant(variant)
        btfcut.mitsuba.register()
        image = mi.render(mi.load_dict(mitsuba_scene(interpolation, light_deg)))
        ours = os.path.join(workdir, "mitsuba.exr")
        mi.Bitmap(image).write(ours)
        pixels = np.array(image)
        self.assertTrue(np.isfinite(pixels).all())
        self.assertGreater(pixels.mean(), 0.01)  # lit, not black
        quality = mssim(workdir, previewer_image(workdir, interpolation, light_deg), ours)
        print(f"{variant} {interpolation}: {json.dumps(quality)}")
        self.assertGreaterEqual(quality["quality"]["mssim"], MIN_MSSIM)
        self.assertLessEqual(quality["quality"]["rmse"], MAX_LINEAR_RMSE)

    def test_scalar_rgb_4d(self):
        self.render_and_compare("scalar_rgb", "4d", LIGHT_DEG)

    def test_llvm_ad_rgb_6d(self):
        self.render_and_compare("llvm_ad_rgb", "6d", LIGHT_DEG)

    def test_llvm_ad_rgb_4d_grazing_light(self):
        self.render_and_compare("llvm_ad_rgb", "4d", GRAZING_LIGHT_DEG)


class CosineRule(unittest.TestCase):
    """shading_weights: the Previewer's LightFactor (renderer.h) for data that include the cosine."""

    def test_fade_horizon_and_bad_values(self):
        def light(deg):
            return [math.sin(math.radians(deg)), 0.0, math.cos(math.radians(deg))]
        view = np.array([[0, 0, 1]] * 6, dtype=np.float32)
        lights = np.array([light(0), light(60), light(80), light(90.5), light(30), light(30)], dtype=np.float32)
        values = np.array([[0.5] * 3, [0.5] * 3, [0.5] * 3, [0.5] * 3, [-0.01] * 3, [np.nan] * 3], dtype=np.float32)
        w = btfcut.mitsuba.shading_weights(view, lights, values, 75.0)
        cos80, cos75 = math.cos(math.radians(80)), math.cos(math.radians(75))
        # float32 arithmetic: 1e-6 relative.
        np.testing.assert_allclose(w[:, 0], [0.5, 0.5, 0.5 * cos80 / cos75, 0, 0, 0], rtol=1e-6, atol=0)
        below = btfcut.mitsuba.shading_weights(np.array([light(91)], dtype=np.float32), lights[:1], values[:1], 75.0)
        self.assertEqual(float(below.max()), 0.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
