#!/usr/bin/env bash
# clang-format (.clang-format at the root) over every C, C++ and OpenCL source git tracks.
#   scripts/format.sh           rewrite the files in place
#   scripts/format.sh --check   change nothing; list the files that differ and exit 1 (ctest format_check)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
formatter=${CLANG_FORMAT:-clang-format}
command -v "$formatter" > /dev/null || { echo "format.sh: $formatter not found (scripts/install-deps.sh installs it)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.c' '*.cpp' '*.h' '*.cl' ':!:tests/fuzz/corpus/*')
[ ${#files[@]} -gt 0 ] || { echo "format.sh: no sources found (not a git checkout?)" >&2; exit 1; }
case "${1:-}" in
  "") printf '%s\0' "${files[@]}" | xargs -0 -n 64 "$formatter" -i ;;
  --check)
    differ=$(printf '%s\0' "${files[@]}" | xargs -0 -n 64 "$formatter" --dry-run 2>&1 | grep -oE '^[^:]+:[0-9]+:[0-9]+: warning' | cut -d: -f1 | sort -u || true)
    if [ -n "$differ" ]; then
      echo "format.sh: $(echo "$differ" | wc -l) of ${#files[@]} files differ from .clang-format (scripts/format.sh rewrites them):" >&2
      echo "$differ" >&2
      exit 1
    fi
    echo "format.sh: ${#files[@]} files match .clang-format" ;;
  *) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac
