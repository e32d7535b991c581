"""The bundled example as users run it (scripts/mitsuba/render.sh -> examples/mitsuba/render.py),
at 32 x 32 and 2 spp so that it stays short: our plugin and the raw-data baseline render the scene,
write an EXR and a report with the lookups they counted; a missing input is a usage error."""

import json
import os
import subprocess
import sys
import unittest

import mitsuba as mi
import numpy as np

import btfcut_test_support as support

RENDER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "mitsuba", "render.py")


def render(workdir, name, *args):
    out, report = os.path.join(workdir, name + ".exr"), os.path.join(workdir, name + ".json")
    r = subprocess.run([sys.executable, RENDER, support.LDR, out, "--resolution", "32", "--spp", "2",
                        "--report", report, *args], capture_output=True, text=True)
    return r, out, report


class RenderExample(unittest.TestCase):
    def setUp(self):
        self.workdir = support.temp_dir("mitsuba-render")
        mi.set_variant("scalar_rgb")

    def check_image(self, out, report):
        pixels = np.array(mi.Bitmap(out))
        self.assertEqual(pixels.shape[:2], (32, 32))
        self.assertTrue(np.isfinite(pixels).all())
        self.assertGreater(pixels.mean(), 0.01)
        with open(report) as f:
            figures = json.load(f)
        self.assertGreater(figures["btf_lookups"], 32 * 32)  # at least one per pixel that sees the material
        self.assertGreater(figures["btf_lookups_per_second"], 0)
        self.assertGreater(figures["peak_rss_bytes"], 0)
        return pixels, figures

    def test_btfcut_llvm_and_raw_baseline(self):
        r, out, report = render(self.workdir, "btfcut", "--variant", "llvm_ad_rgb", "--backend", "cpu")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("M lookups/s", r.stdout)
        ours, figures = self.check_image(out, report)
        self.assertEqual(figures["material_bytes"], os.path.getsize(support.LDR))
        r, out, report = render(self.workdir, "raw", "--variant", "llvm_ad_rgb", "--bsdf", "raw-nn", "--backend", "cpu")
        self.assertEqual(r.returncode, 0, r.stderr)
        raw, figures = self.check_image(out, report)
        # 81 x 81 directions x 16 texels x 3 channels as float16: what the baseline holds.
        self.assertEqual(figures["material_bytes"], 81 * 81 * 16 * 3 * 2)

    def test_missing_input_is_a_usage_error(self):
        r, _, _ = render(self.workdir, "none", "--variant", "scalar_rgb")
        self.assertEqual(r.returncode, 0, r.stderr)  # the golden file exists: a sanity run in scalar_rgb
        r = subprocess.run([sys.executable, RENDER, os.path.join(self.workdir, "no.codeBTF"), "x.exr"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no.codeBTF: no such file", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
