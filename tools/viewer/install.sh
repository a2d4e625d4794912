#!/usr/bin/env bash
# Installs the pinned npm packages of this folder (package-lock.json) into node_modules/:
# three and esbuild (to rebuild the viewer bundle) and gltf-validator (the scene.glb test).
# Does nothing when they are already installed at the pinned versions.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# npm writes node_modules/.package-lock.json after an install; newer than the lock: done.
if [[ "$here/node_modules/.package-lock.json" -nt "$here/package-lock.json" ]]; then
  exit 0
fi
cd "$here" && npm ci --no-audit --no-fund --loglevel=error
