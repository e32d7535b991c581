# Sourced by the workflow tests: small bundled materials (data/materials/*.xml at SIDE x SIDE texels)
# synthesized into raw folders, and the library that lists them, as YAML and as TSV.
#   make_raw BIN DATA MATERIAL.xml SIDE RAW_DIR
make_raw() {
  local bin=$1 data=$2 material=$3 side=$4 raw=$5 xml
  xml=$(mktemp --suffix=.xml)
  sed -E "s/width=\"[0-9]+\" height=\"[0-9]+\"/width=\"$side\" height=\"$side\"/" "$data/materials/$material" > "$xml"
  grep -q "width=\"$side\"" "$xml" || { echo "make_raw: $material has no width/height to set" >&2; return 1; }
  "$bin/synthesizer" "$xml" "$raw" --quiet --no-log-file
  rm -f "$xml"
}

# The hand-run chain of scripts/run-main.sh for one material: RAW -> OUT/NAME.codeBTF.
#   hand_chain BIN DATA RAW PREPROCESS_CONFIG OUT NAME
hand_chain() {
  local bin=$1 data=$2 raw=$3 prep=$4 out=$5 name=$6 q="--quiet --no-log-file"
  mkdir -p "$out"
  "$bin/preprocessor" "$data/configs/$prep" "$raw" "$out/$name.tempBTF" $q
  "$bin/resampler" "$data/configs/resample.xml" "$out/$name.tempBTF" "$out/$name.onionBTF" $q
  "$bin/compressor" "$data/configs/compress.xml" "$out/$name.onionBTF" "$out/$name.codeBTF" $q
}

fail() { echo "FAILED: $*" >&2; exit 1; }
same_bytes() { cmp -s "$1" "$2" || fail "$1 and $2 differ"; echo "ok: $(basename "$1") equals $(basename "$2") ($(stat -c %s "$1") bytes)"; }

# Sets bin, data and a fresh work=$build/test-tmp/NAME (with raw/), and points library.sh at this
# build's tools and the test venv. Needs root, build and venv set.
start_test() {
  bin=$build/bin data=$root/data work=$build/test-tmp/$1
  rm -rf "$work"
  mkdir -p "$work/raw"
  export BTFCUT_BUILD_DIR=$build BTFCUT_SNAKEMAKE_VENV=$venv
}
