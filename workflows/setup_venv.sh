#!/usr/bin/env bash
# Creates (once) the Snakemake venv of scripts/library.sh from PyPI, every package pinned by
# workflows/requirements.txt; an existing venv with the same pins is kept.
#   setup_venv.sh VENV
set -euo pipefail
venv=${1:?usage: setup_venv.sh VENV}
requirements=$(cd "$(dirname "$0")" && pwd)/requirements.txt
if cmp -s "$requirements" "$venv/requirements.txt" && "$venv/bin/snakemake" --version > /dev/null 2>&1; then
  echo "setup_venv: $venv ready (snakemake $("$venv/bin/snakemake" --version))"
  exit 0
fi
echo "setup_venv: installing Snakemake into $venv (pinned: workflows/requirements.txt)"
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check -r "$requirements"
cp "$requirements" "$venv/requirements.txt"
echo "setup_venv: snakemake $("$venv/bin/snakemake" --version)"
