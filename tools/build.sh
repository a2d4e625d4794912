#!/usr/bin/env bash
# Configures and builds uavsim into BUILD_DIR (default build/release).
# Extra arguments go to CMake at configure time (e.g. -DUAVSIM_SANITIZE=ON).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build/release}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
elif (($#)); then
  cmake -S "$root" -B "$build_dir" "$@"
fi
cmake --build "$build_dir" --parallel "$(nproc)"
