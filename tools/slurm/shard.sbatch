#!/bin/bash
# One shard of a uavsim batch per array task: `sbatch --array=... shard.sbatch OUT`, as
# submit.sh and resume.sh do; what to fly is in OUT/slurm/submit.env (written by
# submit.sh). A requeued or re-submitted task resumes its shard: finished runs are kept.
#SBATCH --requeue
set -euo pipefail
OUT="${1:?usage: sbatch --array=K,... shard.sbatch OUT (submit.sh and resume.sh do it)}"
# shellcheck source=/dev/null
source "$OUT/slurm/submit.env" # UAVSIM, SCENARIO, SHARDS, BATCH_ARGS (quoting kept)
K="${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=0-$((SHARDS - 1))}"
# As many runs at a time as the CPUs Slurm gave the task.
exec "$UAVSIM" batch "$SCENARIO" --shard "$K/$SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$OUT/shard_$K" "${BATCH_ARGS[@]}"
