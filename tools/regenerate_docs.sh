#!/usr/bin/env bash
# Regenerates every generated part of docs/ and the README from the build, in one place, for
# after a merge that adds keys or changes numbers. Each generator rewrites only its own parts:
#   1. tools/format_reference.py --write   docs/format.md's key tables, docs/uavsim.schema.json
#                                          (from `uavsim keys --json`: seconds)
#   2. tools/doc_numbers.py --write        the numbers blocks of docs/*.md and README.md (the
#                                          runs they quote; a few minutes with the slow ones)
#   3. tools/reproduce_papers.sh           docs/paper_results.md (about 10 minutes)
#   4. tools/planner_table.py              docs/planner_comparison.md (about 35 minutes; only
#                                          with PLANNER_TABLE=1, or PLANNER_TABLE=ompl for its
#                                          OMPL section alone, a few minutes)
# Then `ctest -L docs` (under a minute) checks that the committed docs match the program, and
# `ctest -L paper` the paper tables. Timing blocks are rewritten too: run this on an idle
# machine, or commit only the non-timing changes (git add -p).
#
# Usage: tools/regenerate_docs.sh [BIN]   (default build/release/apps/uavsim; FAST=1: skips
#        the slow numbers and the paper tables)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
uavsim=${1:-$root/build/release/apps/uavsim}
python=/usr/bin/python3  # Debian's, with PyYAML
cd "$root"
"$python" tools/format_reference.py --uavsim "$uavsim" --write
if [[ ${FAST:-0} == 1 ]]; then
  "$python" tools/doc_numbers.py --uavsim "$uavsim" --jobs 2 --write --fast
  exit 0
fi
"$python" tools/doc_numbers.py --uavsim "$uavsim" --jobs 2 --write
tools/reproduce_papers.sh "$uavsim"
case ${PLANNER_TABLE:-0} in
  1) "$python" tools/planner_table.py --uavsim "$uavsim" --out docs/planner_comparison.md ;;
  ompl) "$python" tools/planner_table.py --uavsim "$uavsim" --out docs/planner_comparison.md --ompl-only ;;
esac
git -C "$root" status --short docs README.md
