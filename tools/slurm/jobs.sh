# shellcheck shell=bash
# Sourced by submit.sh and resume.sh: the jobs of a submission (OUT/slurm/jobs, one
# "shards ID RANGE" or "merge ID" line per submitted job) that Slurm still runs or queues.

# Prints "ID TASK NAME" per queued or running job or array task of OUT (TASK is N/A
# for the merge job); nothing when none is.
active_jobs() {
  local jobs_file="$1/slurm/jobs" id
  [[ -f "$jobs_file" ]] || return 0
  # One at a time: squeue refuses an id it has forgotten (finished long ago), and such
  # a job is not active.
  for id in $(awk '{print $2}' "$jobs_file"); do
    squeue --noheader --array --jobs="$id" --format='%F %K %j' \
      --states=PENDING,RUNNING,SUSPENDED,CONFIGURING,COMPLETING,REQUEUED 2>/dev/null || true
  done
}
