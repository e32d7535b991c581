"""The Evaluator's failures as Python exceptions: one class per btfcut_status, the C API's message
as the text, so that a Python user reads what a C or C++ user reads."""


class BtfcutError(Exception):
    """Any failure of the Evaluator; `status` is the C API's btfcut_status number."""

    status = 5


class InvalidArgumentError(BtfcutError, ValueError):
    status = 1


class BtfIoError(BtfcutError, OSError):
    """The file could not be read (missing, unreadable)."""

    status = 2


class DataError(BtfcutError):
    """The file is not a valid codeBTF (truncated, corrupted, unsupported)."""

    status = 3


class OpenCLError(BtfcutError):
    status = 4


class InternalError(BtfcutError):
    status = 5


_BY_STATUS = {c.status: c for c in (InvalidArgumentError, BtfIoError, DataError, OpenCLError, InternalError)}


def error_for_status(status, message):
    return _BY_STATUS.get(status, InternalError)(message)
