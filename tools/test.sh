#!/usr/bin/env bash
# README quick start, second command: install, build (Release, warnings as errors)
# and run the whole test suite. Exits non-zero when any test fails.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
export BUILD_DIR=${BUILD_DIR:-$root/build/release}
"$root/tools/build.sh"
cd "$BUILD_DIR"
ctest --output-on-failure --parallel "$(nproc)" "$@"
