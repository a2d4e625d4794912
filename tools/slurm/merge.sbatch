#!/bin/bash
# Joins the shard folders of a batch into OUT/merged: `sbatch merge.sbatch OUT`, as
# submit.sh and resume.sh do, depending on the shard tasks with afterok.
set -euo pipefail
OUT="${1:?usage: sbatch merge.sbatch OUT (submit.sh and resume.sh do it)}"
# shellcheck source=/dev/null
source "$OUT/slurm/submit.env" # UAVSIM, SHARDS
dirs=()
for ((k = 0; k < SHARDS; ++k)); do dirs+=("$OUT/shard_$k"); done
exec "$UAVSIM" merge "${dirs[@]}" --out "$OUT/merged"
