"""btfcut: compressed BTFs (codeBTF) decoded at random access through the Evaluator's C API, and a
Mitsuba 3 BSDF (btfcut.mitsuba.register()). See docs/python.md and docs/mitsuba.md."""

from .errors import BtfcutError, BtfIoError, DataError, InternalError, InvalidArgumentError, OpenCLError
from .material import Discretization, Material

__version__ = "0.1.0"
__all__ = ["Material", "Discretization", "BtfcutError", "InvalidArgumentError", "BtfIoError", "DataError",
           "OpenCLError", "InternalError"]
