"""Importance sampling of the plugin through Mitsuba's own chi-square test (mitsuba.chi2) at several
view directions, for sampling="btf" (from the compressed data) and sampling="cosine".

The btf density is piecewise constant over the Onion-Slices cells (docs/evaluator.md), with jumps
inside histogram bins: ires=8 sub-steps per bin integrate it to well within the test's
significance level 0.01 (Mitsuba's default, with its Sidak correction over the runs)."""

import os
import unittest

import drjit as dr
import mitsuba as mi

mi.set_variant("llvm_ad_rgb")

import btfcut.mitsuba  # noqa: E402
import btfcut_test_support as support  # noqa: E402
from mitsuba.chi2 import BSDFAdapter, ChiSquareTest, SphericalDomain  # noqa: E402

btfcut.mitsuba.register()
# A rejected run writes chi2_data.py (density and histogram) into the working directory: keep it
# in this test's temp folder, where it can be looked at.
os.chdir(support.temp_dir("mitsuba-chi2"))

VIEWS = [[0.0, 0.0, 1.0], [0.5, 0.3, 0.81], [-0.6, 0.2, 0.77], [0.05, -0.96, 0.27]]


def run_chi2(sampling, wi, uv):
    plugin = {"type": "btfcut", "filename": support.LDR, "backend": "cpu", "sampling": sampling}
    sample_func, pdf_func = BSDFAdapter("btfcut", plugin, wi=dr.normalize(mi.ScalarVector3f(wi)), uv=uv)
    test = ChiSquareTest(domain=SphericalDomain(), sample_func=sample_func, pdf_func=pdf_func,
                         sample_dim=3, sample_count=400000, res=41, ires=8)
    ok = test.run()
    return ok, test.messages


class ImportanceSampling(unittest.TestCase):
    def test_btf_sampling(self):
        for k, wi in enumerate(VIEWS):
            ok, messages = run_chi2("btf", wi, [0.1 + 0.2 * k, 0.7])
            self.assertTrue(ok, f"wi={wi}: {messages}")

    def test_cosine_sampling(self):
        ok, messages = run_chi2("cosine", VIEWS[1], [0.4, 0.4])
        self.assertTrue(ok, messages)

    def test_a_wrong_pdf_is_rejected(self):
        # The test's power: the btf samples judged against the cosine density must fail.
        plugin = {"type": "btfcut", "filename": support.LDR, "backend": "cpu"}
        sample_btf, _ = BSDFAdapter("btfcut", plugin, wi=dr.normalize(mi.ScalarVector3f(VIEWS[1])))
        _, pdf_cos = BSDFAdapter("btfcut", dict(plugin, sampling="cosine"), wi=dr.normalize(mi.ScalarVector3f(VIEWS[1])))
        test = ChiSquareTest(domain=SphericalDomain(), sample_func=sample_btf, pdf_func=pdf_cos,
                             sample_dim=3, sample_count=400000, res=41, ires=8)
        self.assertFalse(test.run())


if __name__ == "__main__":
    unittest.main(verbosity=2)
