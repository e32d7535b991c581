#!/usr/bin/env bash
# Installs every Debian package that btfcut's build, tests, benchmarks and tools need.
# Idempotent; run as root on Debian 12. Skips apt-get entirely when everything is present.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  ccache  # compiler cache: worktrees and extra build trees share objects (cmake/BtfcutCompilerCache.cmake)
  # OpenCL: PoCL's CPU device, the ICD loader, C and C++ headers, clinfo for diagnosis
  pocl-opencl-icd ocl-icd-opencl-dev ocl-icd-libopencl1 opencl-c-headers opencl-clhpp-headers clinfo
  # libraries of the product
  libflann-dev liblz4-dev libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev
  libpugixml-dev libglm-dev libglfw3-dev zlib1g-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libeigen3-dev  # the PCA/SVD baseline's dense linear algebra (utils/PcaBaseline), header-only
  libisal-dev  # Intel ISA-L: the CRC-32 of every block read (3.4x zlib's speed here, the same values)
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # fuzzing (scripts/fuzz.sh, tests/fuzz): clang with libFuzzer and the sanitizer runtimes, llvm-symbolizer
  clang libclang-rt-14-dev llvm
  clang-format  # scripts/format.sh and ctest format_check (.clang-format)
  # scripts (benchmark and study drivers)
  python3
  # Debian packages (scripts/package.sh: CPack runs dpkg-shlibdeps and file) and their test in a
  # fresh Debian root (scripts/test-packages.sh)
  dpkg-dev file debootstrap
  # previewer MSSIM test: a venv with scikit-image from PyPI (tests/utils/previewer/setup_skimage_venv.sh)
  python3-venv
  # Mitsuba 3 plugin (python/, scripts/mitsuba): Dr.Jit's llvm_ad_rgb variant loads LLVM 19 at run
  # time (LLVM 15 and 16 abort in Dr.Jit: "Cannot select fmaximum/fminimum"); bookworm main has it
  libllvm19
  # material libraries on Slurm (scripts/slurm/cluster.sh, tests/workflows: a one-node cluster)
  slurmctld slurmd slurm-client munge
  # OpenGL rasterizer and previewer_int: libepoxy (GL loader), Mesa's llvmpipe under Xvfb for tests
  libepoxy-dev xvfb xauth libgl1-mesa-dri libglx-mesa0 mesa-utils
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
