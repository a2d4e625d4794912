#!/usr/bin/env bash
# Installs the Debian packages of tools/debian-packages.txt, only when one is missing
# (so a second call costs nothing), then tools/viewer's pinned npm packages (from the npm
# registry, once). Needs root, as on a fresh Debian 12 machine.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mapfile -t packages < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  # node and npm from elsewhere (e.g. NodeSource's nodejs, which bundles npm) will do.
  [[ $p == nodejs ]] && command -v node > /dev/null && continue
  [[ $p == npm ]] && command -v npm > /dev/null && continue
  missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi
# The pinned npm packages of tools/viewer (the glTF validator the tests run).
"$here/viewer/install.sh"
