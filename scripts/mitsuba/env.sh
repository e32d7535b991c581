# Sourced by render.sh and benchmark.sh: creates the venv on first use (setup-venv.sh) and points
# the package at the Evaluator library and Dr.Jit at LLVM 19. Sets $venv and $root.
#   BTFCUT_MITSUBA_VENV: the venv (default BUILD_DIR/mitsuba-venv in a checkout, else
#   ~/.cache/btfcut/mitsuba-venv); BTFCUT_BUILD_DIR (default build/): its
#   lib/libbtfcut_evaluator.so is used when present, else the installed libbtfcut-evaluator0;
#   BTFCUT_EVALUATOR_LIBRARY and DRJIT_LIBLLVM_PATH, when set, win.
mitsuba_scripts=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$mitsuba_scripts/../.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
if [ -d "$build" ]; then
  venv=${BTFCUT_MITSUBA_VENV:-$build/mitsuba-venv}
else  # installed (share/btfcut/mitsuba): the venv goes to the user's cache
  venv=${BTFCUT_MITSUBA_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/btfcut/mitsuba-venv}
fi
"$mitsuba_scripts/setup-venv.sh" "$venv" >&2
if [ -z "${BTFCUT_EVALUATOR_LIBRARY:-}" ] && [ -e "$build/lib/libbtfcut_evaluator.so" ]; then
  export BTFCUT_EVALUATOR_LIBRARY="$build/lib/libbtfcut_evaluator.so"
fi
# Dr.Jit's llvm variants need LLVM 19 (Debian: libllvm19, scripts/install-deps.sh); 15 and 16 abort.
if [ -z "${DRJIT_LIBLLVM_PATH:-}" ]; then
  for candidate in /usr/lib/*/libLLVM.so.19* /usr/lib/llvm-19/lib/libLLVM.so*; do
    if [ -e "$candidate" ]; then export DRJIT_LIBLLVM_PATH="$candidate"; break; fi
  done
fi
