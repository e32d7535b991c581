#!/usr/bin/env bash
# Creates (once) the accuracy-vs-time study's Python venv with matplotlib and numpy from PyPI.
# Idempotent: an existing venv that imports both is kept.  Usage: setup-venv.sh VENV_DIR
set -euo pipefail
venv=${1:?VENV_DIR}
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import matplotlib, numpy" 2>/dev/null; then
  echo "study venv: $venv ready"
  exit 0
fi
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check "matplotlib>=3.5" "numpy>=1.21"
"$venv/bin/python" -c "import matplotlib; print('study venv: matplotlib', matplotlib.__version__)"
