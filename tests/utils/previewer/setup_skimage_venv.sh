#!/usr/bin/env bash
# Creates (once) a Python venv with scikit-image from PyPI in the build tree, for the MSSIM
# reference test. Idempotent: an existing venv that imports skimage is kept.
set -euo pipefail
venv="$1"
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import skimage" 2>/dev/null; then
  echo "setup_skimage_venv: $venv ready"
  exit 0
fi
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check "scikit-image>=0.19"
"$venv/bin/python" -c "import skimage; print('setup_skimage_venv: scikit-image', skimage.__version__)"
