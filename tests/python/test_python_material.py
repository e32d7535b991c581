"""The btfcut Python package against the C++ API: evaluate on random coordinates (bit-equal, same
backend), metadata, sampling consistency, and errors that become exceptions with the C API's text."""

import os
import shutil
import threading
import unittest

import numpy as np

import btfcut
import btfcut_test_support as support


def random_queries(seed, n):
    rng = np.random.default_rng(seed)
    uv = rng.uniform(-0.5, 1.5, size=(n, 2)).astype(np.float32)  # outside [0, 1) too: tiling
    return support.random_directions(rng, n), support.random_directions(rng, n), uv


class EvaluateAgainstCpp(unittest.TestCase):
    def setUp(self):
        self.workdir = support.temp_dir("python-evaluate")

    def check_equal(self, path, interpolation, backend):
        wi, wo, uv = random_queries(7, 4096)
        with btfcut.Material(path, interpolation=interpolation, backend=backend) as m:
            ours = m.evaluate(wi, wo, uv)
        records = np.concatenate([uv, wi, wo], axis=1)
        theirs = support.reference_evaluate(path, interpolation, backend, records, self.workdir)
        self.assertEqual(ours.shape, (4096, m.channels))
        self.assertTrue(np.isfinite(ours).all())
        # Bit-equal: the same Evaluate on the same float inputs (only the records' layout differs).
        np.testing.assert_array_equal(ours.reshape(-1).view(np.uint32), theirs.view(np.uint32),
                                      err_msg=f"{path} {interpolation} {backend}")

    def test_cpu_every_mode(self):
        for path in (support.LDR, support.HDR):
            for mode in ("nearest", "4d", "6d"):
                self.check_equal(path, mode, "cpu")

    def test_opencl_4d_and_6d(self):
        for mode in ("4d", "6d"):
            self.check_equal(support.LDR, mode, "opencl")

    def test_non_finite_coordinates_give_finite_values(self):
        with btfcut.Material(support.LDR, backend="cpu") as m:
            nan = np.float32(np.nan)
            wi = np.array([[nan, 0, 1], [0, 0, 1], [np.inf, 0, 1]], dtype=np.float32)
            wo = np.array([[0, 0, 1], [nan, nan, nan], [0, 0, 1]], dtype=np.float32)
            uv = np.array([[0.5, 0.5], [0.5, 0.5], [nan, -np.inf]], dtype=np.float32)
            self.assertTrue(np.isfinite(m.evaluate(wi, wo, uv)).all())

    def test_threads_share_a_material(self):
        # ctypes releases the GIL for each call; the package serialises calls on one material (one
        # OpenCL queue serves it), so two threads get the same results as one.
        wi, wo, uv = random_queries(3, 20000)
        with btfcut.Material(support.LDR, backend="cpu") as m:
            expected = m.evaluate(wi, wo, uv)
            results = [None, None]

            def work(k):
                results[k] = m.evaluate(wi, wo, uv)

            threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            for r in results:
                np.testing.assert_array_equal(r, expected)


class Metadata(unittest.TestCase):
    def test_matches_the_cpp_api(self):
        for path in (support.LDR, support.HDR):
            info, error = support.reference_info(path)
            self.assertIsNone(error)
            with btfcut.Material(path, backend="cpu") as m:
                self.assertEqual((m.width, m.height, m.channels, m.hdr),
                                 (info["width"], info["height"], info["channels"], info["hdr"]))
                d = m.discretization
                self.assertEqual([d.view_azimuths, d.view_elevations, d.alphas, d.betas], info["counts"])
                self.assertEqual(len(m.materials), info["materials"])
                self.assertEqual(m.name, m.materials[0])
                self.assertEqual(m.material_index, 0)
                self.assertEqual(m.file_bytes, os.path.getsize(path))
                self.assertIn(m.name, repr(m))
                # Chosen by name and by index: the same material (a set's other members are
                # covered by the C++ API's materials tests; no multi-material file is bundled).
                with btfcut.Material(path, backend="cpu", material=m.name) as by_name, \
                        btfcut.Material(path, backend="cpu", material=0) as by_index:
                    self.assertEqual((by_name.material_index, by_index.material_index), (0, 0))
                    wi, wo, uv = random_queries(2, 256)
                    np.testing.assert_array_equal(by_name.evaluate(wi, wo, uv), m.evaluate(wi, wo, uv))
                with self.assertRaisesRegex(btfcut.InvalidArgumentError, f"no material {len(m.materials)}"):
                    btfcut.Material(path, backend="cpu", material=len(m.materials))


class Sampling(unittest.TestCase):
    def test_samples_are_upper_hemisphere_with_their_pdf(self):
        rng = np.random.default_rng(11)
        n = 2000
        wi = support.random_directions(rng, n)
        wi[:, 2] = np.abs(wi[:, 2]) + 0.05
        uv = rng.uniform(0, 1, size=(n, 2)).astype(np.float32)
        with btfcut.Material(support.LDR, backend="cpu") as m:
            wo, pdf = m.sample(wi, uv, rng.uniform(0, 1, size=(n, 2)))
            self.assertTrue((pdf > 0).all() and np.isfinite(pdf).all())
            # Unit to float rounding (a few ulp), never below the horizon.
            np.testing.assert_allclose(np.linalg.norm(wo, axis=1), 1.0, atol=1e-5)
            self.assertTrue((wo[:, 2] >= 0).all())
            # pdf() is the density sample() drew from (same cell); a sample on a cell edge may
            # land in the neighbour, so 1 % of them may differ.
            mismatch = np.mean(np.abs(m.pdf(wi, wo, uv) - pdf) > 1e-6 * pdf)
            self.assertLessEqual(mismatch, 0.01)

    def test_pdf_integrates_to_one(self):
        # Monte Carlo over the hemisphere with 200k uniform directions: the estimate of the
        # integral has a relative standard error of about 0.3 % here; 3 % is far outside it.
        rng = np.random.default_rng(5)
        n = 200000
        wo = support.random_directions(rng, n)
        wo[:, 2] = np.abs(wo[:, 2])
        wi = np.tile(np.array([[0.3, -0.2, 0.93]], dtype=np.float32), (n, 1))
        uv = np.full((n, 2), 0.3, dtype=np.float32)
        with btfcut.Material(support.LDR, backend="cpu") as m:
            integral = np.mean(m.pdf(wi, wo, uv)) * 2 * np.pi
        self.assertAlmostEqual(integral, 1.0, delta=0.03)


class Errors(unittest.TestCase):
    def setUp(self):
        self.workdir = support.temp_dir("python-errors")

    def assert_same_error_as_cpp(self, path, expected_class):
        _, error = support.reference_info(path)
        self.assertIsNotNone(error, path)
        status, message = error
        with self.assertRaises(expected_class) as caught:
            btfcut.Material(path, backend="cpu")
        self.assertEqual(caught.exception.status, status)
        self.assertEqual(str(caught.exception), message)
        self.assertIn(path, message)

    def test_missing_file(self):
        self.assert_same_error_as_cpp(os.path.join(self.workdir, "no-such.codeBTF"), btfcut.BtfIoError)

    def test_truncated_and_corrupted_files(self):
        with open(support.LDR, "rb") as f:
            data = f.read()
        cases = {"truncated-header": data[:20], "truncated-half": data[: len(data) // 2],
                 "truncated-one": data[:-1], "bad-magic": b"XXXX" + data[4:]}
        for name, bytes_ in cases.items():
            path = os.path.join(self.workdir, name + ".codeBTF")
            with open(path, "wb") as f:
                f.write(bytes_)
            self.assert_same_error_as_cpp(path, btfcut.BtfcutError)
        # Flipped bytes through the file: any may be caught by a checksum, a size or a value check,
        # or decode to other (finite) values; none may crash.
        for offset in range(0, len(data), max(1, len(data) // 64)):
            corrupted = bytearray(data)
            corrupted[offset] ^= 0xA5
            path = os.path.join(self.workdir, "flipped.codeBTF")
            with open(path, "wb") as f:
                f.write(corrupted)
            try:
                with btfcut.Material(path, backend="cpu") as m:
                    wi, wo, uv = random_queries(1, 64)
                    self.assertTrue(np.isfinite(m.evaluate(wi, wo, uv)).all())
            except btfcut.BtfcutError as e:
                self.assertIn(path, str(e))

    def test_invalid_arguments(self):
        with self.assertRaisesRegex(btfcut.InvalidArgumentError, "interpolation must be one of"):
            btfcut.Material(support.LDR, interpolation="5d")
        with self.assertRaisesRegex(btfcut.InvalidArgumentError, "backend must be one of"):
            btfcut.Material(support.LDR, backend="gpu")
        with self.assertRaisesRegex(btfcut.InvalidArgumentError, "no-such-material"):
            btfcut.Material(support.LDR, material="no-such-material", backend="cpu")
        with btfcut.Material(support.LDR, backend="cpu") as m:
            with self.assertRaisesRegex(btfcut.InvalidArgumentError, r"wi must have shape \(n, 3\)"):
                m.evaluate(np.zeros((4, 2)), np.zeros((4, 3)), np.zeros((4, 2)))
            with self.assertRaisesRegex(btfcut.InvalidArgumentError, "uv has 3 rows, expected 4"):
                m.evaluate(np.zeros((4, 3)), np.zeros((4, 3)), np.zeros((3, 2)))
        with self.assertRaisesRegex(btfcut.InvalidArgumentError, "is closed"):
            m.evaluate(np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 2)))


if __name__ == "__main__":
    unittest.main(verbosity=2)
