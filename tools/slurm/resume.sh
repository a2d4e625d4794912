#!/bin/bash
# Resumes a batch submitted by submit.sh: re-submits its unfinished shards (or the ones
# given), which keep their finished runs and fly only the missing ones, and a merge job
# that runs once they and any shard still queued have finished. See README.md.
#   tools/slurm/resume.sh OUT [K...] [--time T] [--mem M] [--cpus-per-task N]
#                         [--partition P] [--account A] [--qos Q]
# The options replace the submission's for these jobs (a shard that timed out wants a
# longer --time).
# shellcheck disable=SC2153,SC2154 # SHARDS, cpus, slurm_opts, extra_opts: from the env files
set -euo pipefail
fail() {
  echo "resume.sh: error: $*" >&2
  exit 2
}
[[ $# -ge 1 ]] || {
  echo "usage: tools/slurm/resume.sh OUT [K...] [--time T] [--mem M] [--cpus-per-task N] [--partition P] [--account A] [--qos Q]" >&2
  echo "  (default: every unfinished shard, with the options of the submission)" >&2
  exit 2
}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=jobs.sh
source "$here/jobs.sh"
OUT="$(realpath -m "$1")"
shift
[[ -f "$OUT/slurm/submit.env" && -f "$OUT/slurm/sbatch.env" ]] ||
  fail "$OUT was not submitted by tools/slurm/submit.sh (no $OUT/slurm/submit.env)"
# shellcheck source=/dev/null
source "$OUT/slurm/submit.env" # UAVSIM, SCENARIO, SHARDS, BATCH_ARGS
# shellcheck source=/dev/null
source "$OUT/slurm/sbatch.env" # slurm_opts, extra_opts, cpus

require_slurm sbatch squeue
active="$(active_jobs "$OUT")"
if grep -q ' uavsim-merge$' <<<"$active"; then
  fail "a merge job of $OUT is still queued ($(awk '/ uavsim-merge$/ {print $1}' <<<"$active")): it runs once the shards succeed; scancel it first to resume by hand"
fi
queued=() # array job ids with a shard still queued or running
declare -A busy=()
while read -r id task _; do
  [[ -n "$id" ]] || continue
  busy[$task]="$id"
  queued+=("$id")
done <<<"$active"

named=() # the shards given
while [[ $# -gt 0 ]]; do
  opt="${1%%=*}"
  if [[ "$1" == --*=* ]]; then
    value="${1#*=}"
    shift
  elif [[ "$1" == --* ]]; then
    [[ $# -ge 2 ]] || fail "$1 needs a value"
    value="$2"
    shift 2
  else
    named+=("$1")
    shift
    continue
  fi
  case "$opt" in
    --time | --mem | --partition | --account | --qos) slurm_opts+=("$opt=$value") ;; # the last one counts
    --cpus-per-task)
      [[ "$value" =~ ^[1-9][0-9]*$ ]] || fail "--cpus-per-task must be a positive whole number"
      cpus="$value"
      ;;
    *) fail "unknown option '$opt' (see the usage: tools/slurm/resume.sh)" ;;
  esac
done

shards=()
if ((${#named[@]})); then
  declare -A given=()
  for k in "${named[@]}"; do
    if [[ ! "$k" =~ ^[0-9]{1,7}$ ]] || ((10#$k >= SHARDS)); then
      fail "shard '$k' is not one of 0..$((SHARDS - 1))"
    fi
    k=$((10#$k))
    [[ -z "${given[$k]:-}" ]] || continue # named twice (0 and 00 too): submitted once
    given[$k]=1
    [[ -z "${busy[$k]:-}" ]] || fail "shard $k is still queued or running (job ${busy[$k]}_$k); wait for it or scancel it first"
    shards+=("$k")
  done
else
  # Unfinished: no summary.json yet (a shard writes it when its last run is done).
  for ((k = 0; k < SHARDS; ++k)); do
    [[ -f "$OUT/shard_$k/summary.json" || -n "${busy[$k]:-}" ]] || shards+=("$k")
  done
fi

dependency=""
if ((${#shards[@]})); then
  list="$(IFS=,; echo "${shards[*]}")"
  array=$(sbatch --parsable --array="$list" --job-name=uavsim-shard --cpus-per-task="$cpus" \
    --output="$OUT/slurm/logs/shard-%A_%a.log" "${slurm_opts[@]}" "${extra_opts[@]}" \
    "$here/shard.sbatch" "$OUT")
  array="${array%%;*}"
  echo "shards $array $list" >>"$OUT/slurm/jobs"
  echo "shards: job $array (array $list)"
  dependency="afterok:$array"
fi
# Shards still queued from before: the merge waits for them too (and refuses a failed one).
for id in $(printf '%s\n' "${queued[@]}" | sort -u); do
  dependency="${dependency:+$dependency,}afterany:$id"
done
merge_opts=(--job-name=uavsim-merge --cpus-per-task=1 --output="$OUT/slurm/logs/merge-%j.log")
[[ -z "$dependency" ]] || merge_opts+=(--dependency="$dependency" --kill-on-invalid-dep=yes)
merge=$(sbatch --parsable "${merge_opts[@]}" "${slurm_opts[@]}" "${extra_opts[@]}" \
  "$here/merge.sbatch" "$OUT")
merge="${merge%%;*}"
echo "merge $merge" >>"$OUT/slurm/jobs"
echo "merge: job $merge${dependency:+ (after $dependency)}"
echo "results: $OUT/merged/{runs.csv,summary.json,report.html}; logs: $OUT/slurm/logs/"
