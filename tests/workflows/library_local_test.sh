#!/usr/bin/env bash
# scripts/library.sh --cores on this machine: a 3-material library of 8x8 materials (one in 2 shards,
# one broken) through workflows/Snakefile. Checks: a bad description fails naming its field, the
# whole material's codeBTF is byte-identical to the hand-run chain's, the broken one fails alone and
# its row says so, `keep: [codeBTF]` removes the tempBTF/onionBTF, and a re-run without the broken
# material redoes nothing that exists.
#   library_local_test.sh ROOT BUILD VENV
set -euo pipefail
root=$1 build=$2 venv=$3
. "$root/tests/workflows/small_library.sh"
start_test library_local
mkdir -p "$work/raw/broken"
make_raw "$bin" "$data" default.xml 8 "$work/raw/weave"
make_raw "$bin" "$data" lacquer_glossy.xml 8 "$work/raw/lacquer"
cat > "$work/library.yaml" <<YAML
materials:
  - {name: weave, input: raw/weave, layout: ubo2003}
  - {name: lacquer, input: raw/lacquer, layout: utia, shards: 2}
  - {name: broken, input: raw/broken, layout: ubo2003}
keep: [codeBTF]
YAML
bash "$root/scripts/library.sh" --help | grep -q "LIBRARY.yaml OUT" || fail "--help"
# A bad description fails before any work, naming the file and the field.
printf 'materials:\n  - {name: w, input: raw/weave, layout: bonn}\n' > "$work/bad.yaml"
if bash "$root/scripts/library.sh" "$work/bad.yaml" "$work/bad" --cores 1 > "$work/bad.log" 2>&1; then fail "a bad layout ran"; fi
grep -q "bad.yaml: materials\[0\].layout: 'bonn': one of ubo2003, utia, atrium" "$work/bad.log" || fail "bad layout message: $(tail -5 "$work/bad.log")"
[ ! -e "$work/bad/w.tempBTF" ] || fail "a bad library preprocessed"
out=$work/out
status=0
bash "$root/scripts/library.sh" "$work/library.yaml" "$out" --cores 2 > "$work/run1.log" 2>&1 || status=$?
[ "$status" -eq 1 ] || { tail -30 "$work/run1.log"; fail "a failed material must make the run exit 1 (got $status)"; }
for name in weave lacquer; do
  for f in "$name.codeBTF" "$name.compare.json" "$name.preview.png" "$name.compare/compressed.png"; do
    [ -s "$out/$f" ] || { tail -30 "$work/run1.log"; fail "$f is missing"; }
  done
  [ ! -e "$out/$name.tempBTF" ] && [ ! -e "$out/$name.onionBTF" ] || fail "keep: [codeBTF] left $name's tempBTF/onionBTF"
done
[ ! -e "$out/broken.codeBTF" ] || fail "broken has a codeBTF"
grep -q "^broken,not done" "$out/library.csv" || fail "library.csv does not list broken as not done: $(cat "$out/library.csv")"
grep -q "^weave,ok,,[0-9.]*,[0-9.]*,0\.[0-9]*,[0-9]*," "$out/library.csv" || fail "weave's row: $(grep ^weave "$out/library.csv")"
grep -q "^lacquer,ok,2," "$out/library.csv" || fail "lacquer's row: $(grep ^lacquer "$out/library.csv")"
echo "ok: the broken material failed alone; library.csv:"
cat "$out/library.csv"
hand_chain "$bin" "$data" "$work/raw/weave" preprocess_ubo2003.xml "$work/hand" weave
same_bytes "$out/weave.codeBTF" "$work/hand/weave.codeBTF"
"$bin/btfinfo" "$out/lacquer.codeBTF" --verify > /dev/null || fail "the merged lacquer.codeBTF does not verify"

# Without the broken material: done, and nothing that exists is made again.
sed -i '/name: broken/d' "$work/library.yaml"
before=$(stat -c %Y.%s "$out/weave.codeBTF" "$out/lacquer.codeBTF")
sleep 1
bash "$root/scripts/library.sh" "$work/library.yaml" "$out" --cores 2 > "$work/run2.log" 2>&1 || { tail -30 "$work/run2.log"; fail "re-run"; }
[ "$(stat -c %Y.%s "$out/weave.codeBTF" "$out/lacquer.codeBTF")" = "$before" ] || fail "the re-run compressed again"
grep -q "rule compress\|rule merge\|rule preprocess" "$work/run2.log" && fail "the re-run ran a compression step"
[ "$(grep -c ',ok,' "$out/library.csv")" -eq 2 ] || fail "library.csv after the re-run: $(cat "$out/library.csv")"
grep -q "| weave | ok |" "$out/library.md" || fail "library.md: $(cat "$out/library.md")"
echo "1 passed, 0 failed"
