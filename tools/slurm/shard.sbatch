#!/bin/bash
# One shard of a uavsim batch per array task. Submit through submit.sh, which sets
# the array size and the environment below; see README.md.
#SBATCH --job-name=uavsim-shard
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=uavsim-shard-%A_%a.log
set -euo pipefail
: "${UAVSIM:=uavsim}"
: "${SCENARIO:?export SCENARIO=path/to/scenario.yaml}"
: "${OUT:?export OUT=folder for the shard folders}"
: "${SHARDS:?export SHARDS=number of shards (the array size)}"
K="${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=0-$((SHARDS - 1))}"

# A requeued or re-submitted task resumes its shard: finished runs are kept.
# UAVSIM_BATCH_ARGS may hold --runs N, --seed N, --set KEY=VALUE ... (the same for
# every shard, or merge refuses them).
# shellcheck disable=SC2086
exec "$UAVSIM" batch "$SCENARIO" --shard "$K/$SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$OUT/shard_$K" ${UAVSIM_BATCH_ARGS:-}
