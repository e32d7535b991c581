#!/usr/bin/env bash
# The libFuzzer harnesses of tests/fuzz (docs/reliability.md), built with clang in their own tree.
#   scripts/fuzz.sh --list                  the targets
#   scripts/fuzz.sh TARGET SECONDS          fuzz one target (one process, nice -n 15)
#   scripts/fuzz.sh --all SECONDS           each target in turn, SECONDS each
#   scripts/fuzz.sh --replay                run every target once over its committed corpus
#   scripts/fuzz.sh --build                 (re)build the fuzzing tree only
#   scripts/fuzz.sh --seeds BUILD           rewrite tests/fuzz/corpus/*/ seeds with BUILD's fuzz_make_seeds
# Each command first brings the tree up to date (incremental). BTFCUT_FUZZ_BUILD_DIR picks the tree
# (default build-fuzz). New inputs go to BUILD/fuzz-work/corpus,
# crashes to BUILD/fuzz-work/artifacts; the committed corpus is only read. Exit 1 when a target crashed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_FUZZ_BUILD_DIR:-$root/build-fuzz}
corpus=$root/tests/fuzz/corpus
work=$build/fuzz-work
targets=(temp_btf onion_btf code_btf state_btf pca_btf btfraster config obj raw_names bonn_dfmf bonn_fmf bonn_pvf bonn_bdi)

usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

build_tree() {
  # RelWithDebInfo etc. would add -DNDEBUG and -O2; "None" leaves cmake/BtfcutFuzzing.cmake's flags alone.
  mkdir -p "$build"
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DBTFCUT_FUZZING=ON \
    -DBTFCUT_BUILD_BENCHMARKS=OFF > "$build/fuzz-configure.log" 2>&1 || { cat "$build/fuzz-configure.log" >&2; exit 1; }
  nice -n 10 cmake --build "$build" -j "${BTFCUT_FUZZ_JOBS:-2}" --target "${targets[@]/#/fuzz_}" > "$build/fuzz-build.log" 2>&1 ||
    { tail -50 "$build/fuzz-build.log" >&2; exit 1; }
}

known() {
  local t
  for t in "${targets[@]}"; do [ "$t" = "$1" ] && return 0; done
  echo "fuzz.sh: unknown target '$1' (scripts/fuzz.sh --list)" >&2
  exit 2
}

run_target() {
  local target=$1 seconds=$2
  known "$target"
  mkdir -p "$work/corpus/$target" "$work/artifacts"
  echo "fuzz.sh: $target for $seconds s"
  # One process on one core; rss and timeout limits turn a huge allocation or a hang into a finding.
  nice -n 15 "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$target-" \
    "$work/corpus/$target" "$corpus/$target" 2>&1 | tee "$work/$target.log" | grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|ERROR|SUMMARY|stat::" || true
  ! grep -qE "ERROR: (libFuzzer|AddressSanitizer|UndefinedBehaviorSanitizer)|runtime error:|fuzz assertion failed" "$work/$target.log"
}

case "${1:-}" in
  --list) printf '%s\n' "${targets[@]}" ;;
  --build) build_tree ;;
  --seeds)
    [ $# -eq 2 ] || usage
    "$2/fuzz/fuzz_make_seeds" "$root" "$corpus" ;;
  --replay)
    build_tree
    mkdir -p "$work"
    for t in "${targets[@]}"; do "$build/fuzz/fuzz_$t" -runs=0 "$corpus/$t" > "$work/replay.$t.log" 2>&1 || { cat "$work/replay.$t.log" >&2; exit 1; }; done
    echo "fuzz.sh: ${#targets[@]} corpora replayed, no crash" ;;
  --all)
    [ $# -eq 2 ] || usage
    build_tree
    failed=0
    for t in "${targets[@]}"; do run_target "$t" "$2" || failed=1; done
    exit $failed ;;
  ""|-h|--help) usage ;;
  *)
    [ $# -eq 2 ] || usage
    known "$1"
    build_tree
    run_target "$1" "$2" ;;
esac
