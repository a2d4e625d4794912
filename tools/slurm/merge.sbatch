#!/bin/bash
# Joins the shard folders of a batch once every array task has succeeded (submit.sh
# makes it depend on the array with afterok).
#SBATCH --job-name=uavsim-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=uavsim-merge-%j.log
set -euo pipefail
: "${UAVSIM:=uavsim}"
: "${OUT:?export OUT=folder holding shard_0 ... shard_M-1}"
: "${SHARDS:?export SHARDS=number of shards}"
dirs=()
for ((k = 0; k < SHARDS; ++k)); do dirs+=("$OUT/shard_$k"); done
exec "$UAVSIM" merge "${dirs[@]}" --out "$OUT/merged"
