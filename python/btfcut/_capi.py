"""Loads libbtfcut_evaluator and declares the C API (btfcut/evaluator_c.h) for ctypes. ctypes
releases the GIL for the whole of each call, so a batch decodes while other Python threads run."""

import ctypes
import ctypes.util
import os

from .errors import error_for_status

_float_p = ctypes.POINTER(ctypes.c_float)


class QueryArrays(ctypes.Structure):
    """btfcut_query_arrays: structure of arrays, element i of each is query i."""

    _fields_ = [("x", _float_p), ("y", _float_p), ("view", _float_p * 3), ("light", _float_p * 3)]


class Info(ctypes.Structure):
    _fields_ = [("width", ctypes.c_uint32), ("height", ctypes.c_uint32), ("channels", ctypes.c_uint32),
                ("hdr", ctypes.c_int), ("counts", ctypes.c_uint32 * 4)]


def _find_library():
    explicit = os.environ.get("BTFCUT_EVALUATOR_LIBRARY")
    if explicit:
        return explicit
    found = ctypes.util.find_library("btfcut_evaluator")
    if found:
        return found
    raise ImportError(
        "btfcut: libbtfcut_evaluator not found: install the libbtfcut-evaluator0 package "
        "(scripts/package.sh), or set BTFCUT_EVALUATOR_LIBRARY to the path of libbtfcut_evaluator.so "
        "(a build tree has it in build/lib)")


def _declare(lib):
    material_p = ctypes.c_void_p
    status = ctypes.c_int
    signatures = {
        "btfcut_last_error": (ctypes.c_char_p, []),
        "btfcut_open_material": (status, [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint32,
                                          ctypes.POINTER(material_p)]),
        "btfcut_close": (None, [material_p]),
        "btfcut_get_info": (status, [material_p, ctypes.POINTER(Info)]),
        "btfcut_get_material_count": (status, [material_p, ctypes.POINTER(ctypes.c_uint32)]),
        "btfcut_get_material_name": (status, [material_p, ctypes.c_uint32, ctypes.POINTER(ctypes.c_char_p)]),
        "btfcut_get_material_index": (status, [material_p, ctypes.POINTER(ctypes.c_uint32)]),
        "btfcut_evaluate_arrays": (status, [material_p, ctypes.POINTER(QueryArrays), ctypes.c_size_t,
                                            ctypes.c_int, ctypes.c_int, _float_p]),
        "btfcut_sample_light_arrays": (status, [material_p, ctypes.POINTER(QueryArrays), _float_p, _float_p,
                                                ctypes.c_size_t, ctypes.c_int, _float_p * 3, _float_p]),
        "btfcut_light_pdf_arrays": (status, [material_p, ctypes.POINTER(QueryArrays), ctypes.c_size_t,
                                             ctypes.c_int, _float_p]),
    }
    for name, (restype, argtypes) in signatures.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes
    return lib


lib = _declare(ctypes.CDLL(_find_library()))


def check(status):
    """Raises the exception of a failed call with the C API's message (read on this thread)."""
    if status != 0:
        raise error_for_status(status, lib.btfcut_last_error().decode("utf-8", "replace"))


def float_pointer(array):
    return array.ctypes.data_as(_float_p)
