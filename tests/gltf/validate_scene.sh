#!/usr/bin/env bash
# Flies three scenarios (moving obstacles, meshes and a power line, a landing) and checks
# each scene.glb with the Khronos glTF validator: no errors. Skips (exit 77) when node or
# the validator is missing, except under CI=true, where that is a failure.
# Usage: validate_scene.sh UAVSIM_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
uavsim=$1 source=$2 work=$3
validator_dir=$source/tools/viewer
skip() {
  if [[ "${CI:-}" == true ]]; then
    echo "FAIL (CI=true): $1" >&2
    exit 1
  fi
  echo "skipped: $1" >&2
  exit 77
}
command -v node > /dev/null || skip "node is not installed (tools/setup.sh installs it)"
[[ -d "$validator_dir/node_modules/gltf-validator" ]] ||
  skip "gltf-validator is not installed (run tools/viewer/install.sh)"
rm -rf "$work" && mkdir -p "$work"
for scenario in bird_crossing inspection_astar landing_approach; do
  "$uavsim" run "$source/scenarios/$scenario.yaml" --quiet --out "$work/$scenario" > /dev/null
done
node "$validator_dir/validate_gltf.js" "$work"/*/scene.glb
