#!/usr/bin/env bash
# Builds the Debian packages btfcut, libbtfcut-evaluator0 and libbtfcut-evaluator-dev into OUT_DIR
# with CPack (cmake/BtfcutPackaging.cmake), from the build tree BTFCUT_BUILD_DIR (default build/),
# which is configured first; only what gets installed is built (target btfcut_installed, no tests).
# Dependencies on Debian's libraries are computed by dpkg-shlibdeps. A .deb appears in OUT_DIR
# only complete, and only when cpack made all three.
# Usage: bash scripts/package.sh OUT_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
if [ $# -ne 1 ]; then
  echo "usage: scripts/package.sh OUT_DIR" >&2
  exit 2
fi
mkdir -p "$1"
out=$(cd "$1" && pwd)

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BTFCUT_BUILD_TYPE:-Release}"
cmake --build "$build" -j "$(nproc)" --target btfcut_installed

# CPack works in a staging folder beside OUT_DIR's files (same file system, so the final mv is a
# rename); a failed run leaves no partial package behind.
staging=$(mktemp -d "$out/.package.XXXXXX")
trap 'rm -rf "$staging"' EXIT
start=$SECONDS
if ! cpack --config "$build/CPackConfig.cmake" -B "$staging" > "$staging/cpack.log" 2>&1; then
  cat "$staging/cpack.log" >&2
  echo "package: cpack failed (log above)" >&2
  exit 1
fi
debs=("$staging"/*.deb)
if [ ${#debs[@]} -ne 3 ] || [ ! -e "${debs[0]}" ]; then
  cat "$staging/cpack.log" >&2
  echo "package: expected 3 .deb files from cpack, got: ${debs[*]##*/}" >&2
  exit 1
fi
for deb in "${debs[@]}"; do
  mv -f "$deb" "$out/"
done
echo "package: ${#debs[@]} packages in $out ($((SECONDS - start)) s)"
for deb in "${debs[@]}"; do
  f="$out/${deb##*/}"
  printf '  %-48s %6s KiB  Depends: %s\n' "${f##*/}" "$(( $(stat -c %s "$f") / 1024 ))" \
    "$(dpkg-deb -f "$f" Depends)"
done
