"""The Mitsuba 3 BSDF plugin "btfcut": a codeBTF on a surface, evaluated and importance-sampled from
the compressed data. btfcut.mitsuba.register() after mi.set_variant(...); docs/mitsuba.md.

Conventions: view = si.wi, light = wo, both in Mitsuba's local shading frame (s = dp/du, t = n x s,
n). The texture follows the Previewer's "image" orientation (docs/previewer.md): row 0 of the
material at v = 1, so the BTF's x axis is s, its y axis (increasing rows) -t and its texture
coordinates (u, 1 - v) * uv_scale. The measured data contain the light's cosine (photographs under
a lamp of fixed intensity), so eval() returns the BTF itself, which is what Mitsuba's eval (f times
the cosine) means here, faded above `fade_above_deg` by cos(theta_o) / cos(fade) to reach zero at
the horizon: the Previewer's rule (utils/Previewer/preview/sampler.h).
"""

import math
import threading
import time

import numpy as np

from .material import Material, _choice

_SAMPLING = ("btf", "cosine")


def shading_weights(view, light, values, fade_above_deg):
    """What eval() returns for BTF values (n, channels) at local view and light rows (n, 3): the
    Previewer's cosine rule, zero where either direction is at or below the horizon, never NaN
    and never negative."""
    cos_fade = math.cos(math.radians(fade_above_deg))
    view_z = view[:, 2]
    light_z = light[:, 2]
    fade = np.where(light_z >= cos_fade, 1.0, light_z / np.float32(max(cos_fade, 1e-6))).astype(np.float32)
    fade = np.where((view_z > 0) & (light_z > 0), fade, 0.0).astype(np.float32)
    # Quantised codebooks can decode a dark value slightly below zero; radiance cannot be negative
    # (and Mitsuba's film rejects such samples), so those become 0, as non-finite ones do.
    out = values * fade[:, None]
    return np.where(np.isfinite(out) & (out > 0), out, 0.0).astype(np.float32)


def to_btf_frame(rows):
    """Mitsuba (s, t, n) rows to the BTF frame (x = s, y = -t, z = n); its own inverse."""
    out = np.array(rows, dtype=np.float32, copy=True)
    out[:, 1] = -out[:, 1]
    return out


# BSDFs of one scene that name the same material (a sphere and a plane with different uv_scale)
# share one Material: one copy of the codebooks, one OpenCL program build. Mitsuba builds a scene's
# objects on several threads at once, so the check and the open are one locked step (without the
# lock two BSDFs could both open the file).
_materials = {}
_materials_lock = threading.Lock()


def _open_btfcut(filename, props, interpolation, backend):
    material = props["material"] if props.has_property("material") else None
    if isinstance(material, str) and material.isdigit():
        material = int(material)
    key = (filename, interpolation, backend, material)
    with _materials_lock:
        if key not in _materials:
            _materials[key] = Material(filename, interpolation=interpolation, backend=backend, material=material)
        return _materials[key]


def _make_plugin_class(mi, dr, open_material):
    jit = dr.is_jit_v(mi.Float)

    def rows(value, width, lanes=1):
        # Scalar variants give (width,), JIT ones (width, lanes); a width-1 JIT array (Mitsuba's
        # chi-square adapter passes one si.wi for all samples) broadcasts to the lanes of the call.
        a = np.asarray(value, dtype=np.float32).reshape(width, -1).T
        return np.ascontiguousarray(np.broadcast_to(a, (max(lanes, a.shape[0]), width)))

    def lanes(*values):
        return max(dr.width(v) for v in values) if jit else 1

    def to_float(column):
        return mi.Float(np.ascontiguousarray(column, dtype=np.float32)) if jit else float(column[0])

    def to_color(values):
        if values.shape[1] == 1:
            values = np.repeat(values, 3, axis=1)
        return mi.Color3f(*(to_float(values[:, k]) for k in range(3)))

    def to_vector(values):
        return mi.Vector3f(*(to_float(values[:, k]) for k in range(3)))

    class BtfcutBSDF(mi.BSDF):
        instances = []

        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            filename = str(mi.Thread.thread().file_resolver().resolve(props["filename"]))
            self.interpolation = props["interpolation"] if props.has_property("interpolation") else "4d"
            backend = props["backend"] if props.has_property("backend") else "auto"
            self.uv_scale = float(props["uv_scale"]) if props.has_property("uv_scale") else 1.0
            self.sampling = props["sampling"] if props.has_property("sampling") else "btf"
            _choice({s: s for s in _SAMPLING}, self.sampling, "sampling")
            self.fade_above_deg = float(props["fade_above_deg"]) if props.has_property("fade_above_deg") else 75.0
            self.material = open_material(filename, props, self.interpolation, backend)
            if self.material.channels not in (1, 3):
                raise ValueError(f"btfcut: {filename}: the plugin renders RGB (3 channels) or grey (1); "
                                 f"the material has {self.material.channels}")
            # For the figures: BTF evaluations and the seconds spent in them, and in sample/pdf.
            self.lookups, self.lookup_seconds, self.sampling_seconds = 0, 0.0, 0.0
            BtfcutBSDF.instances.append(self)
            flags = mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide | mi.BSDFFlags.SpatiallyVarying
            self.m_components = [flags]
            self.m_flags = flags

        # Coordinates ----------------------------------------------------------------------------
        def _uv(self, si, n):
            uv = rows(si.uv, 2, n) * np.float32(self.uv_scale)
            uv[:, 1] = np.float32(self.uv_scale) - uv[:, 1]
            return uv

        def _weights(self, view, light, uv):
            start = time.perf_counter()
            values = self.material.evaluate(view, light, uv)
            self.lookup_seconds += time.perf_counter() - start
            self.lookups += values.shape[0]
            return shading_weights(view, light, values, self.fade_above_deg)

        def _sample_btf(self, view, uv, u):
            start = time.perf_counter()
            light, pdf = self.material.sample(view, uv, u)
            self.sampling_seconds += time.perf_counter() - start
            return light, pdf

        def _pdf(self, view, light, uv):
            if self.sampling == "cosine":
                return np.where((view[:, 2] > 0) & (light[:, 2] > 0), np.maximum(light[:, 2], 0) / np.pi, 0)
            start = time.perf_counter()
            pdf = self.material.pdf(view, light, uv)
            self.sampling_seconds += time.perf_counter() - start
            return np.where(view[:, 2] > 0, pdf, 0)

        # The BSDF interface ---------------------------------------------------------------------
        def _directions(self, si, wo):
            n = lanes(si.wi, si.uv, wo)
            return to_btf_frame(rows(si.wi, 3, n)), to_btf_frame(rows(wo, 3, n)), self._uv(si, n)

        def eval(self, ctx, si, wo, active=True):
            view, light, uv = self._directions(si, wo)
            return dr.select(active, to_color(self._weights(view, light, uv)), 0.0)

        def pdf(self, ctx, si, wo, active=True):
            view, light, uv = self._directions(si, wo)
            return dr.select(active, to_float(self._pdf(view, light, uv).astype(np.float32)), 0.0)

        def eval_pdf(self, ctx, si, wo, active=True):
            view, light, uv = self._directions(si, wo)
            value = to_color(self._weights(view, light, uv))
            pdf = to_float(self._pdf(view, light, uv).astype(np.float32))
            return dr.select(active, value, 0.0), dr.select(active, pdf, 0.0)

        def sample(self, ctx, si, sample1, sample2, active=True):
            n = lanes(si.wi, si.uv, sample2)
            view = to_btf_frame(rows(si.wi, 3, n))
            uv = self._uv(si, n)
            u = rows(sample2, 2, n)
            if self.sampling == "btf":
                light, pdf = self._sample_btf(view, uv, u)
            else:
                light = rows(mi.warp.square_to_cosine_hemisphere(sample2), 3, n)
                pdf = np.maximum(light[:, 2], 0) / np.pi
            pdf = np.where(view[:, 2] > 0, pdf, 0).astype(np.float32)
            value = self._weights(view, light, uv)
            weight = np.where(pdf[:, None] > 0, value / np.where(pdf > 0, pdf, 1)[:, None], 0).astype(np.float32)
            bs = dr.zeros(mi.BSDFSample3f, view.shape[0]) if jit else mi.BSDFSample3f()
            bs.wo = to_vector(to_btf_frame(light))
            bs.pdf = to_float(pdf)
            bs.eta = 1.0
            bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = mi.UInt32(0)
            active = active & (bs.pdf > 0)
            return bs, dr.select(active, to_color(weight), 0.0)

        def traverse(self, callback):
            pass

        def to_string(self):
            m = self.material
            return (f"{type(m).__name__}[filename={m.path!r}, material={m.name!r}, interpolation={self.interpolation!r}, "
                    f"uv_scale={self.uv_scale}, sampling={self.sampling!r}, {m.width}x{m.height} texels, "
                    f"{m.file_bytes} bytes]")

    return BtfcutBSDF


def register(name="btfcut", open_material=_open_btfcut):
    """Registers the BSDF plugin `name` for the current Mitsuba variant (call after
    mi.set_variant). In JIT variants it turns symbolic loops and calls off (wavefront mode): the
    BSDF calls into the Evaluator on the host, which a recorded (symbolic) kernel cannot do.

    open_material(filename, props, interpolation, backend) makes what the BSDF looks values up in:
    a btfcut.Material by default; anything with its evaluate/sample/pdf, channels and metadata
    (the raw-data baseline of examples/mitsuba does this). Returns the plugin class, whose
    `instances` lists every BSDF made, for their `lookups` counts."""
    import drjit as dr
    import mitsuba as mi

    if dr.is_jit_v(mi.Float):
        dr.set_flag(dr.JitFlag.SymbolicLoops, False)
        dr.set_flag(dr.JitFlag.SymbolicCalls, False)
    cls = _make_plugin_class(mi, dr, open_material)
    mi.register_bsdf(name, lambda props: cls(props))
    return cls
