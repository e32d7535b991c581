"""btfcut.Material: one material of a codeBTF, evaluated, sampled and its density queried on NumPy
arrays. Every method is one C API call over structure-of-arrays columns: no Python per sample."""

import ctypes
import os
import threading

import numpy as np

from . import _capi
from .errors import InvalidArgumentError

_BACKENDS = {"auto": 0, "opencl": 1, "cpu": 2}
_INTERPOLATIONS = {"nearest": 0, "4d": 1, "6d": 2}
_WRAPS = {"tile": 0, "clamp": 1}


def _choice(table, value, what):
    try:
        return table[value]
    except (KeyError, TypeError):
        raise InvalidArgumentError(f"btfcut: {what} must be one of {', '.join(table)}; got {value!r}") from None


def _columns(name, array, width, count=None):
    """(n, width) float32 columns, contiguous each, for the C API's arrays."""
    a = np.asarray(array, dtype=np.float32)
    if a.ndim == 1 and a.shape[0] == width:
        a = a.reshape(1, width)
    if a.ndim != 2 or a.shape[1] != width:
        raise InvalidArgumentError(f"btfcut: {name} must have shape (n, {width}); got {a.shape}")
    if count is not None and a.shape[0] != count:
        raise InvalidArgumentError(f"btfcut: {name} has {a.shape[0]} rows, expected {count} (as wi)")
    return [np.ascontiguousarray(a[:, k]) for k in range(width)]


class Discretization:
    """Sample counts of the angular grid: view azimuths and elevations, light alphas and betas
    (Onion-Slices, docs/coordinates.md)."""

    def __init__(self, counts):
        self.view_azimuths, self.view_elevations, self.alphas, self.betas = (int(c) for c in counts)

    def __repr__(self):
        return (f"Discretization(view_azimuths={self.view_azimuths}, view_elevations={self.view_elevations}, "
                f"alphas={self.alphas}, betas={self.betas})")


class Material:
    """A codeBTF material.

    path: the codeBTF file. interpolation: "nearest", "4d" (multilinear over view and light
    angles, nearest texel) or "6d" (and bilinear between texels). backend: "auto" (OpenCL when a
    device works, else C++), "cpu" or "opencl". material: for a file holding several materials,
    a name (str) or a 0-based index (int); default the first. wrap: "tile" or "clamp" for texture
    coordinates outside [0, 1).

    Directions are in the surface frame (z = normal, x along texture columns, y along rows), any
    non-zero length: wi the view (towards the camera), wo the light; uv in [0, 1) per material tile.
    """

    def __init__(self, path, interpolation="4d", backend="auto", material=None, wrap="tile"):
        self._handle = None
        # Material::Evaluate is not reentrant (one OpenCL queue per material): calls on one
        # material take turns; other Python threads run meanwhile (ctypes drops the GIL).
        self._lock = threading.Lock()
        self.path = os.fspath(path)
        self._interpolation = _choice(_INTERPOLATIONS, interpolation, "interpolation")
        self.interpolation = interpolation
        self._wrap = _choice(_WRAPS, wrap, "wrap")
        backend_code = _choice(_BACKENDS, backend, "backend")
        name, index = None, 0
        if isinstance(material, str):
            name = material.encode("utf-8")
        elif material is not None:
            if isinstance(material, bool) or not isinstance(material, int) or material < 0:
                raise InvalidArgumentError(f"btfcut: material must be a name or an index >= 0; got {material!r}")
            index = material
        handle = ctypes.c_void_p()
        _capi.check(_capi.lib.btfcut_open_material(self.path.encode("utf-8"), backend_code, name, index,
                                                   ctypes.byref(handle)))
        self._handle = handle
        info = _capi.Info()
        _capi.check(_capi.lib.btfcut_get_info(self._handle, ctypes.byref(info)))
        self.width, self.height, self.channels = int(info.width), int(info.height), int(info.channels)
        self.hdr = bool(info.hdr)
        self.discretization = Discretization(info.counts)
        self.file_bytes = os.path.getsize(self.path)
        count, chosen = ctypes.c_uint32(), ctypes.c_uint32()
        _capi.check(_capi.lib.btfcut_get_material_count(self._handle, ctypes.byref(count)))
        _capi.check(_capi.lib.btfcut_get_material_index(self._handle, ctypes.byref(chosen)))
        names = []
        for k in range(count.value):
            text = ctypes.c_char_p()
            _capi.check(_capi.lib.btfcut_get_material_name(self._handle, k, ctypes.byref(text)))
            names.append(text.value.decode("utf-8"))
        self.materials = names
        self.material_index = int(chosen.value)
        self.name = names[self.material_index]

    # Lifetime -----------------------------------------------------------------------------------
    def close(self):
        if self._handle:
            _capi.lib.btfcut_close(self._handle)
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        self.close()

    def __repr__(self):
        return (f"btfcut.Material({self.path!r}, material={self.name!r}, {self.width}x{self.height} texels, "
                f"{self.channels} channels, {self.discretization}, interpolation={self.interpolation!r})")

    # Batches ------------------------------------------------------------------------------------
    def _queries(self, wi, uv, wo=None):
        if not self._handle:
            raise InvalidArgumentError(f"btfcut: material {self.path} is closed")
        view = _columns("wi", wi, 3)
        n = view[0].shape[0]
        texture = _columns("uv", uv, 2, n)
        light = _columns("wo", wo, 3, n) if wo is not None else None
        q = _capi.QueryArrays()
        q.x, q.y = (_capi.float_pointer(c) for c in texture)
        for k in range(3):
            q.view[k] = _capi.float_pointer(view[k])
            if light is not None:
                q.light[k] = _capi.float_pointer(light[k])
        keep = (view, texture, light)  # the arrays must outlive the call
        return q, n, keep

    def evaluate(self, wi, wo, uv):
        """The BTF at each (uv, wi = view, wo = light): float32 array (n, channels), linear."""
        q, n, _keep = self._queries(wi, uv, wo)
        out = np.empty((n, self.channels), dtype=np.float32)
        with self._lock:
            _capi.check(_capi.lib.btfcut_evaluate_arrays(self._handle, ctypes.byref(q), n,
                                                         self._interpolation, self._wrap,
                                                         _capi.float_pointer(out)))
        return out

    def sample(self, wi, uv, u):
        """Light directions drawn in proportion to the BTF's luminance (nearest view sample and texel,
        docs/evaluator.md): u (n, 2) uniform in [0, 1). Returns (wo (n, 3) unit, pdf (n,) per sr)."""
        q, n, _keep = self._queries(wi, uv)
        u1, u2 = _columns("u", u, 2, n)
        light = [np.empty(n, dtype=np.float32) for _ in range(3)]
        pdf = np.empty(n, dtype=np.float32)
        out = (ctypes.POINTER(ctypes.c_float) * 3)(*(_capi.float_pointer(c) for c in light))
        with self._lock:
            _capi.check(_capi.lib.btfcut_sample_light_arrays(
                self._handle, ctypes.byref(q), _capi.float_pointer(u1), _capi.float_pointer(u2), n,
                self._wrap, out, _capi.float_pointer(pdf)))
        return np.stack(light, axis=1), pdf

    def pdf(self, wi, wo, uv):
        """The density (solid angle) with which `sample` draws wo; 0 at or below the horizon."""
        q, n, _keep = self._queries(wi, uv, wo)
        pdf = np.empty(n, dtype=np.float32)
        with self._lock:
            _capi.check(_capi.lib.btfcut_light_pdf_arrays(self._handle, ctypes.byref(q), n,
                                                          self._wrap, _capi.float_pointer(pdf)))
        return pdf
