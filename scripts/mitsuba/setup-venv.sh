#!/usr/bin/env bash
# Creates (once) the Python venv that the Mitsuba 3 plugin, its tests and render.sh use: pinned
# Mitsuba, Dr.Jit and NumPy from PyPI, and our package (python/) installed from this checkout.
# Idempotent: a venv whose pins and package are current is kept.  Usage: setup-venv.sh VENV_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
venv=${1:?usage: setup-venv.sh VENV_DIR}
requirements="$here/requirements.txt"

# The stamp records what the venv was built from: the pins and the package's sources.
stamp=$(cat "$requirements" "$root"/python/pyproject.toml "$root"/python/btfcut/*.py | sha256sum | cut -c1-16)
if [ -x "$venv/bin/python" ] && [ "$(cat "$venv/.btfcut-stamp" 2>/dev/null)" = "$stamp" ]; then
  echo "mitsuba venv: $venv ready"
  exit 0
fi
echo "mitsuba venv: creating $venv (Mitsuba, Dr.Jit, NumPy from PyPI; first time takes a minute)" >&2
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check -r "$requirements"
"$venv/bin/pip" install --quiet --disable-pip-version-check --force-reinstall --no-deps "$root/python"
# btfcut is only found, not imported: importing it loads libbtfcut_evaluator, which a caller locates.
"$venv/bin/python" -c "import importlib.util, mitsuba, drjit, numpy
assert importlib.util.find_spec('btfcut'), 'btfcut not installed'
print('mitsuba venv: mitsuba', mitsuba.__version__, 'drjit', drjit.__version__, 'numpy', numpy.__version__)"
echo "$stamp" > "$venv/.btfcut-stamp"
