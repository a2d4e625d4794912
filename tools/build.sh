#!/usr/bin/env bash
# Configures and builds uavsim into BUILD_DIR (default build/release), with warnings as errors
# (UAVSIM_WERROR=OFF in the environment turns that off). The quick start's two commands both
# build here with the same options, so the second rebuilds only what changed.
# Extra arguments go to CMake at configure time (e.g. -DUAVSIM_SANITIZE=ON).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build/release}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
options=(-DUAVSIM_WERROR="${UAVSIM_WERROR:-ON}" "$@")
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${options[@]}"
elif ! grep -q "^UAVSIM_WERROR:BOOL=${UAVSIM_WERROR:-ON}\$" "$build_dir/CMakeCache.txt" || (($#)); then
  cmake -S "$root" -B "$build_dir" "${options[@]}"
fi
# One job more than cores: a compile waiting on the disk leaves its core to another.
cmake --build "$build_dir" --parallel "$(($(nproc) + 1))"
