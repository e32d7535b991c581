"""The raw-data baseline for the figures of docs/mitsuba.md: a small NumPy reimplementation of
what the open Mitsuba 3 BTF plugin `measuredbtf` (elerac/btf-rendering) does, on the same
material, so that both render side by side in one run.

measuredbtf keeps the measured images of a UBO2003 BTF uncompressed in memory, one per (view,
light) pair of the 81 x 81 measured directions, takes the nearest texel and blends 4 nearest
(view, light) pairs by inverse distance. Here the "measured images" are the codeBTF decoded once
(nearest) at those 81 x 81 directions for every texel, kept as float16; a lookup takes the nearest
texel, the 2 nearest measured views x the 2 nearest measured lights (4 pairs) and blends them with
weights 1 / (angle to the view + angle to the light). measuredbtf samples a fixed GGX lobe; the
baseline samples the cosine lobe (both ignore the data)."""

import math
import threading
import time

import numpy as np

# UBO2003's 81 directions: (elevation in degrees, azimuths on that ring).
UBO_RINGS = ((0, 1), (15, 6), (30, 12), (45, 18), (60, 20), (75, 24))


def ubo_directions():
    rows = []
    for elevation, count in UBO_RINGS:
        e = math.radians(elevation)
        for k in range(count):
            a = 2 * math.pi * k / count
            rows.append((math.cos(a) * math.sin(e), math.sin(a) * math.sin(e), math.cos(e)))
    return np.array(rows, dtype=np.float32)


def _two_nearest(directions, measured):
    """Indices (n, 2) of the two measured directions nearest to each row, and their angles."""
    cosines = directions @ measured.T
    index = np.argpartition(-cosines, 1, axis=1)[:, :2]
    angle = np.arccos(np.clip(np.take_along_axis(cosines, index, axis=1), -1, 1))
    return index, angle


class RawNearestBtf:
    """The material as measuredbtf holds it: `evaluate(wi, wo, uv)` like btfcut.Material's."""

    def __init__(self, material, progress=print):
        self.path, self.name = material.path, material.name
        self.width, self.height, self.channels = material.width, material.height, material.channels
        self.directions = ubo_directions()
        n = len(self.directions)
        ys, xs = np.meshgrid((np.arange(self.height) + 0.5) / self.height, (np.arange(self.width) + 0.5) / self.width,
                             indexing="ij")
        uv = np.stack([xs.ravel(), ys.ravel()], axis=1).astype(np.float32)
        texels = uv.shape[0]
        self.table = np.empty((n, n, self.height, self.width, self.channels), dtype=np.float16)
        start = time.perf_counter()
        light = np.repeat(self.directions, texels, axis=0)
        uv_all = np.tile(uv, (n, 1))
        for v in range(n):
            view = np.broadcast_to(self.directions[v], light.shape)
            values = material.evaluate(view, light, uv_all)
            self.table[v] = values.reshape(n, self.height, self.width, self.channels)
            if progress and (v + 1) % 27 == 0:
                progress(f"raw baseline: decoded {v + 1}/{n} views ({time.perf_counter() - start:.1f} s)")
        self.build_seconds = time.perf_counter() - start
        self.file_bytes = self.table.nbytes  # what it holds in memory, in place of a file

    def evaluate(self, wi, wo, uv, chunk=1 << 18):
        # In chunks: the distance matrices are 81 floats per lane and direction.
        n = len(wi)
        if n > chunk:
            return np.concatenate([self.evaluate(wi[k:k + chunk], wo[k:k + chunk], uv[k:k + chunk])
                                   for k in range(0, n, chunk)])
        wi = np.asarray(wi, dtype=np.float32)
        wo = np.asarray(wo, dtype=np.float32)
        wi = wi / np.maximum(np.linalg.norm(wi, axis=1, keepdims=True), 1e-20)
        wo = wo / np.maximum(np.linalg.norm(wo, axis=1, keepdims=True), 1e-20)
        frac = np.mod(np.asarray(uv, dtype=np.float32), 1.0)
        x = np.minimum((frac[:, 0] * self.width).astype(np.int64), self.width - 1)
        y = np.minimum((frac[:, 1] * self.height).astype(np.int64), self.height - 1)
        views, view_angle = _two_nearest(wi, self.directions)
        lights, light_angle = _two_nearest(wo, self.directions)
        out = np.zeros((wi.shape[0], self.channels), dtype=np.float32)
        total = np.zeros(wi.shape[0], dtype=np.float32)
        for a in range(2):
            for b in range(2):
                w = 1.0 / (view_angle[:, a] + light_angle[:, b] + 1e-4)
                out += w[:, None] * self.table[views[:, a], lights[:, b], y, x].astype(np.float32)
                total += w
        return out / total[:, None]

    def sample(self, wi, uv, u):
        raise NotImplementedError("the raw baseline samples the cosine lobe (sampling='cosine')")

    def pdf(self, wi, wo, uv):
        raise NotImplementedError("the raw baseline samples the cosine lobe (sampling='cosine')")


def register(mi, progress=print):
    """Registers the plugin "raw_nn_btf" (same parameters as "btfcut"; sampling must be "cosine")."""
    import btfcut
    import btfcut.mitsuba

    tables = {}  # one table per file, shared by the scene's BSDFs as btfcut's plugin shares its Material
    lock = threading.Lock()  # Mitsuba makes a scene's BSDFs on several threads at once

    def open_raw(filename, props, interpolation, backend):
        with lock:
            if filename not in tables:
                with btfcut.Material(filename, interpolation="nearest", backend=backend) as material:
                    tables[filename] = RawNearestBtf(material, progress)
            return tables[filename]

    return btfcut.mitsuba.register("raw_nn_btf", open_material=open_raw)
