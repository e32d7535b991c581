#!/usr/bin/env bash
# The whole test suite in a Sanitize tree: clang, AddressSanitizer + UndefinedBehaviorSanitizer
# (docs/reliability.md, "CI"). The sanitizer defaults (leak suppressions for PoCL and LLVM, halt on
# undefined behaviour) are compiled into every executable of the tree (cmake/sanitize/).
#   scripts/sanitize.sh                     build the tree (incremental) and run ctest in it
#   scripts/sanitize.sh --build             build it only
#   scripts/sanitize.sh -- CTEST_ARGS...    build, then ctest with these arguments (e.g. -R Evaluator)
# BTFCUT_SANITIZE_BUILD_DIR picks the tree (default build-sanitize). clang, not gcc: the same tree
# takes 12 minutes to build with clang and 36 with gcc on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_SANITIZE_BUILD_DIR:-$root/build-sanitize}

usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

build_only=0
ctest_args=()
case "${1:-}" in
  "") ;;
  --build) build_only=1 ;;
  --) shift; ctest_args=("$@") ;;
  *) usage ;;
esac

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize > "$build/sanitize-configure.log" 2>&1 ||
  { cat "$build/sanitize-configure.log" >&2; exit 1; }
start=$SECONDS
cmake --build "$build" -j "$(nproc)"
echo "sanitize.sh: tree $build up to date in $((SECONDS - start)) s"
[ "$build_only" = 1 ] && exit 0
cd "$build"
start=$SECONDS
ctest --output-on-failure -j "$(nproc)" --timeout 1500 "${ctest_args[@]}"
echo "sanitize.sh: suite passed under ASan + UBSan in $((SECONDS - start)) s"
