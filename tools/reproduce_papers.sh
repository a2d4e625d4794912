#!/bin/sh
# Flies the two studies' experiments (docs/paper_results.md says which) and rewrites
# docs/paper_results.md with our numbers beside theirs. Usage: tools/reproduce_papers.sh [BIN]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
exec python3 "$root/tools/reproduce_papers.py" --uavsim "${1:-$root/build/release/apps/uavsim}" \
  --jobs 2 --write "$root/docs/paper_results.md"
