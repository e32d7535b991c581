"""Shared by the Python tests: the build tree's paths (set by tests/python/CMakeLists.txt), a temp
folder per test file, and the C++ reference tool (evaluate_reference.cpp)."""

import json
import os
import subprocess
import tempfile

import numpy as np

GOLDEN_DIR = os.environ["BTFCUT_GOLDEN_DIR"]
LDR = os.path.join(GOLDEN_DIR, "ldr_hfm10.codeBTF")
HDR = os.path.join(GOLDEN_DIR, "hdr_hfm10.codeBTF")
REFERENCE = os.environ["BTFCUT_EVALUATE_REFERENCE"]
BIN_DIR = os.environ["BTFCUT_BIN_DIR"]
DATA_DIR = os.environ["BTFCUT_DATA_DIR"]


def run_tool(args, **kwargs):
    """subprocess.run of one of our executables. Without LD_PRELOAD: in a Sanitize tree the
    interpreter preloads the shared sanitizer runtime for our library (tests/python/CMakeLists.txt),
    and our executables carry the runtime statically; both in one process refuse to start."""
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    return subprocess.run(args, env=env, **kwargs)


def temp_dir(name):
    base = os.environ.get("BTFCUT_TEMP_DIR", tempfile.gettempdir())
    os.makedirs(base, exist_ok=True)
    return tempfile.mkdtemp(prefix=name + "-", dir=base)


def reference_info(path):
    """(metadata dict, None) or (None, (status, message)) from the C++ API's Material::Load."""
    r = run_tool([REFERENCE, path, "--info"], capture_output=True, text=True)
    if r.returncode == 0:
        return json.loads(r.stdout), None
    status, message = r.stdout.split("\n", 1)
    return None, (int(status), message)


def reference_evaluate(path, interpolation, backend, records, workdir):
    """The C++ API's Material::Evaluate on CartesianQuery records (n, 8) float32."""
    queries = os.path.join(workdir, "queries.f32")
    out = os.path.join(workdir, "out.f32")
    np.ascontiguousarray(records, dtype=np.float32).tofile(queries)
    run_tool([REFERENCE, path, interpolation, backend, queries, out], check=True)
    return np.fromfile(out, dtype=np.float32)


def random_directions(rng, n):
    """Unit vectors over the whole sphere plus the hard cases: normal, grazing, just below the
    horizon, very short vectors."""
    d = rng.normal(size=(n, 3)).astype(np.float32)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    hard = np.array([[0, 0, 1], [1, 0, 0], [0, -1, 0], [0.7071, 0.7071, 0], [0.6, 0, -1e-7],
                     [1e-20, 0, 1e-20], [0, 1e-30, 1]], dtype=np.float32)
    d[: len(hard)] = hard
    return d
