#!/usr/bin/env bash
# Rebuilds sim/report/viewer/viewer.min.js, the 3D viewer the reports embed: three.js (the
# version pinned in package-lock.json) and src/viewer.js, bundled and minified by esbuild.
# The bundle is committed, so building uavsim needs neither node nor npm; run this after
# changing src/viewer.js or the pinned versions, and commit the result.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$here/install.sh"
three_version=$(node -p "require('$here/node_modules/three/package.json').version")
"$here/node_modules/.bin/esbuild" "$here/src/viewer.js" --bundle --minify --format=iife \
  --target=es2020 --legal-comments=none --log-level=warning \
  --banner:js="/* uavsim 3D viewer (tools/viewer/src/viewer.js) with three.js $three_version, https://threejs.org, Copyright 2010-2025 Three.js Authors, MIT licence (tools/viewer/LICENSE.three) */" \
  --outfile="$here/../../sim/report/viewer/viewer.min.js"
wc -c "$here/../../sim/report/viewer/viewer.min.js"
