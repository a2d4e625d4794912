#!/usr/bin/env bash
# README quick start, first command: install, build and fly a shipped scenario.
# Usage: tools/quickstart.sh [SCENARIO] (default scenarios/inspection_astar.yaml)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=${1:-$root/scenarios/inspection_astar.yaml}
"$root/tools/setup.sh"
"$root/tools/build.sh"
"$root/build/release/apps/uavsim" run "$scenario"
