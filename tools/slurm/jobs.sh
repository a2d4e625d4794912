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

# Fails (exit 2, before anything is written into OUT) unless each named Slurm command is
# on PATH: a machine without Slurm is told so, not a node blamed.
require_slurm() {
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null 2>&1 ||
      fail "no '$tool' on PATH: run this on a Slurm login node (or load Slurm's module)"
  done
}

# A decimal integer in [0, 2^64 - 1] (a seed), as uavsim reads one.
is_uint64() {
  [[ "$1" =~ ^[0-9]+$ ]] || return 1
  local digits="${1#"${1%%[!0]*}"}"
  digits="${digits:-0}"
  # Twenty digits: compared as text, which orders numbers of equal length.
  # shellcheck disable=SC2071
  ((${#digits} < 20)) || [[ ${#digits} -eq 20 && ! "$digits" > "18446744073709551615" ]]
}
