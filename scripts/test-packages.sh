#!/usr/bin/env bash
# Installs btfcut's Debian packages into a fresh Debian 12 root that it builds itself (debootstrap
# --variant=minbase, from the mirror this machine's apt uses) and checks there what a user would
# meet: apt pulls every run-time dependency; every tool prints its version and git revision; the
# chain synthesizer -> preprocessor -> resampler -> compressor -> btfinfo --verify runs on the
# default material at 4x4 texels with the installed configs and no source tree (the compressor's
# config reaches its data through BTFCUT_DATA_DIR, found next to the installed executable); and
# examples/ builds with find_package(btfcut) against libbtfcut-evaluator-dev and decodes the result.
# Usage: bash scripts/test-packages.sh [DEB_DIR]   (no DEB_DIR: scripts/package.sh builds them)
# Needs root (debootstrap, chroot, mount) and the Debian mirror. BTFCUT_DEBIAN_MIRROR overrides the
# mirror; downloads are cached in BTFCUT_PACKAGE_TEST_CACHE (default /var/cache/btfcut-test-packages).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
start=$SECONDS
fail() {
  echo "test-packages: FAILED: $*" >&2
  exit 1
}
step() { echo "== [$((SECONDS - start)) s] $*"; }

[ "$(id -u)" -eq 0 ] || fail "run as root (debootstrap, chroot and mount need it)"
bash "$root/scripts/install-deps.sh"

work=$(mktemp -d /var/tmp/btfcut-test-packages.XXXXXX)
chroot_dir=$work/root
mounts=()
cleanup() {
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount "${mounts[i]}" 2>/dev/null || umount -l "${mounts[i]}" || true
  done
  # Never delete through a mount that is still there (a bind mount would take the host's files).
  if grep -q " $work/" /proc/mounts; then
    echo "test-packages: mounts remain under $work; not removing it" >&2
  else
    rm -rf --one-file-system "$work"
  fi
}
trap cleanup EXIT

if [ $# -ge 1 ]; then
  debs=$(cd "$1" && pwd)
else
  debs=$work/debs
  step "building the packages (scripts/package.sh)"
  bash "$root/scripts/package.sh" "$debs"
fi
shopt -s nullglob
packages=("$debs"/btfcut_*.deb "$debs"/libbtfcut-evaluator0_*.deb "$debs"/libbtfcut-evaluator-dev_*.deb)
shopt -u nullglob
[ ${#packages[@]} -eq 3 ] || fail "expected one btfcut, libbtfcut-evaluator0 and libbtfcut-evaluator-dev .deb in $debs, found: ${packages[*]:-none}"
version=$(dpkg-deb -f "$debs"/btfcut_*.deb Version)
version=${version%-*}  # the upstream version the tools print, without the Debian release

# The first Debian mirror in this machine's apt sources (deb822 or one-line format).
mirror=${BTFCUT_DEBIAN_MIRROR:-}
if [ -z "$mirror" ]; then
  mirror=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null |
    awk '/^URIs:/ && $2 ~ /\/debian\/?$/ { print $2; exit }')
fi
if [ -z "$mirror" ]; then
  mirror=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
    awk '$1 == "deb" && $2 ~ /\/debian\/?$/ { print $2; exit }' || true)
fi
[ -n "$mirror" ] || fail "no Debian mirror in /etc/apt/sources*; set BTFCUT_DEBIAN_MIRROR"

cache=${BTFCUT_PACKAGE_TEST_CACHE:-/var/cache/btfcut-test-packages}
mkdir -p "$cache/debootstrap" "$cache/apt-archives/partial"

step "debootstrap a minimal Debian 12 (bookworm) into $chroot_dir"
if ! debootstrap --variant=minbase --cache-dir="$cache/debootstrap" bookworm "$chroot_dir" "$mirror" \
  > "$work/debootstrap.log" 2>&1; then
  tail -30 "$work/debootstrap.log" >&2
  fail "debootstrap failed (log above)"
fi
# What every Debian machine has mounted; PoCL reads the CPU topology and memory size from /sys.
mount -t proc proc "$chroot_dir/proc" && mounts+=("$chroot_dir/proc")
mount -t sysfs -o ro sysfs "$chroot_dir/sys" && mounts+=("$chroot_dir/sys")
mount -t tmpfs tmpfs "$chroot_dir/dev/shm" && mounts+=("$chroot_dir/dev/shm")
# apt's download cache only, so that a rerun does not fetch the same .debs again.
mount --bind "$cache/apt-archives" "$chroot_dir/var/cache/apt/archives" &&
  mounts+=("$chroot_dir/var/cache/apt/archives")
cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf" 2>/dev/null || true

# A clean environment: nothing of this machine's (BTFCUT_DATA_DIR, PATH to a build tree) leaks in.
in_root() {
  chroot "$chroot_dir" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive "$@"
}

mkdir -p "$chroot_dir/tmp/debs"
cp "${packages[@]}" "$chroot_dir/tmp/debs/"
step "apt-get install ./btfcut_*.deb ./libbtfcut-evaluator0_*.deb (no recommends)"
before=$(in_root dpkg-query -W -f='${Package}\n' | sort)
if ! in_root sh -c 'apt-get update -q && apt-get install -y -q --no-install-recommends \
    /tmp/debs/btfcut_*.deb /tmp/debs/libbtfcut-evaluator0_*.deb' > "$work/apt-tools.log" 2>&1; then
  tail -30 "$work/apt-tools.log" >&2
  fail "installing the btfcut package failed (log above)"
fi
pulled=$(comm -13 <(echo "$before") <(in_root dpkg-query -W -f='${Package}\n' | sort) | wc -l)
echo "   apt installed $pulled packages; the root is $(du -sh --one-file-system "$chroot_dir" | cut -f1)"

step "every installed tool prints '<tool> $version (git <commit>)'"
tools=$(in_root dpkg-query -L btfcut | grep '^/usr/bin/' || true)
for expected in synthesizer preprocessor resampler compressor btfinfo previewer; do
  grep -qx "/usr/bin/$expected" <<< "$tools" || fail "the btfcut package has no /usr/bin/$expected"
done
for tool in $tools; do
  name=${tool##*/}
  line=$(in_root "$tool" --version) || fail "$name --version exited non-zero"
  [[ $line =~ ^$name\ ${version//./\\.}\ \(git\ ([0-9a-f]{12})(-dirty)?\)$ ]] ||
    fail "$name --version printed '$line'"
  # The revision must be a commit of this repository, not just anything hex.
  git -C "$root" cat-file -e "${BASH_REMATCH[1]}^{commit}" 2>/dev/null ||
    fail "$name was built from ${BASH_REMATCH[1]}, which is no commit of $root"
  echo "   $line"
done

step "the chain on data/materials/default.xml at 4x4 texels, from /usr/share/btfcut"
data=/usr/share/btfcut
[ -f "$chroot_dir$data/materials/default.xml" ] || fail "$data/materials/default.xml is not installed"
[ ! -e "$chroot_dir$root" ] || fail "the source tree $root is visible inside the fresh root"
chain=/tmp/chain
mkdir -p "$chroot_dir$chain"
sed -E 's/width="[0-9]+" height="[0-9]+"/width="4" height="4"/' "$chroot_dir$data/materials/default.xml" \
  > "$chroot_dir$chain/default_4x4.xml"
grep -q 'width="4" height="4"' "$chroot_dir$chain/default_4x4.xml" || fail "could not make the 4x4 material"
# The installed compress.xml, reached through the marker: only the lookup next to the executable
# can resolve it here (no BTFCUT_DATA_DIR, no source tree).
cat > "$chroot_dir$chain/compress.xml" <<'XML'
<BTFCut version="1.0" src="BTFCUT_DATA_DIR/configs/compress.xml"/>
XML
run_chain() {
  in_root sh -ec "
    cd $chain
    synthesizer default_4x4.xml raw --no-progress
    preprocessor $data/configs/preprocess_ubo2003.xml raw default.tempBTF --no-progress
    resampler $data/configs/resample.xml default.tempBTF default.onionBTF --no-progress
    compressor compress.xml default.onionBTF default.codeBTF --no-progress --report compress.json
    btfinfo default.codeBTF --verify
  "
}
run_chain > "$work/chain.log" 2>&1 || { tail -40 "$work/chain.log" >&2; fail "the chain failed (log above)"; }
# And the marker's value itself, as --print-config shows it.
echo '<BTFCut version="1.0"><Material name="BTFCUT_DATA_DIR"/></BTFCut>' > "$chroot_dir$chain/probe.xml"
probe=$(in_root synthesizer $chain/probe.xml unused --print-config) || fail "synthesizer --print-config failed"
grep -q "name=\"$data\"" <<< "$probe" || fail "BTFCUT_DATA_DIR is not $data for an installed tool: $probe"
for f in default.tempBTF default.onionBTF default.codeBTF; do
  [ -s "$chroot_dir$chain/$f" ] || fail "the chain wrote no $f"
done
grep -Eq '^texels: +4 x 4,' "$work/chain.log" || { cat "$work/chain.log" >&2; fail "btfinfo does not show a 4x4 codeBTF"; }
echo "   btfinfo default.codeBTF --verify:"
sed -n '/^file: *default.codeBTF/,$p' "$work/chain.log" | sed 's/^/   /'

step "examples/ against libbtfcut-evaluator-dev (find_package(btfcut))"
if ! in_root sh -c 'apt-get install -y -q --no-install-recommends cmake make g++ \
    /tmp/debs/libbtfcut-evaluator-dev_*.deb /tmp/debs/libbtfcut-evaluator0_*.deb' > "$work/apt-dev.log" 2>&1; then
  tail -30 "$work/apt-dev.log" >&2
  fail "installing the dev package with cmake and g++ failed (log above)"
fi
cp -r "$root/examples" "$chroot_dir/tmp/examples"
if ! in_root sh -ec "
    cmake -S /tmp/examples -B /tmp/examples-build -DCMAKE_BUILD_TYPE=Release
    cmake --build /tmp/examples-build
    /tmp/examples-build/shade_plane $chain/default.codeBTF
    /tmp/examples-build/shade_plane_c $chain/default.codeBTF
  " > "$work/examples.log" 2>&1; then
  tail -40 "$work/examples.log" >&2
  fail "building or running examples/ against the installed packages failed (log above)"
fi
grep -q "btfcut_DIR:PATH=/usr/lib/cmake/btfcut" "$chroot_dir/tmp/examples-build/CMakeCache.txt" ||
  fail "examples/ did not find btfcut through /usr/lib/cmake/btfcut"
tail -2 "$work/examples.log" | sed 's/^/   /'

echo "test-packages: all checks passed in $((SECONDS - start)) s"
