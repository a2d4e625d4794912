#!/bin/bash
# Submits a uavsim batch to Slurm as SHARDS array tasks plus a merge job that runs
# when all of them succeeded.
#   tools/slurm/submit.sh SCENARIO OUT SHARDS [uavsim batch arguments...]
# e.g. tools/slurm/submit.sh scenarios/batch_forest.yaml /scratch/forest 16 --runs 100000
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 SCENARIO OUT SHARDS [--runs N] [--seed N] [--set KEY=VALUE]..." >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SCENARIO="$(realpath "$1")"
OUT="$(realpath -m "$2")"
export SCENARIO OUT SHARDS="$3"
shift 3
export UAVSIM_BATCH_ARGS="$*"
export UAVSIM="${UAVSIM:-$(command -v uavsim || echo uavsim)}"
mkdir -p "$OUT"
array=$(sbatch --parsable --array="0-$((SHARDS - 1))" --export=ALL "$here/shard.sbatch")
merge=$(sbatch --parsable --dependency="afterok:${array%%;*}" --export=ALL "$here/merge.sbatch")
echo "shards: job $array, merge: job $merge; results in $OUT/merged"
