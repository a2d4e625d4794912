#!/bin/bash
# Submits a uavsim batch to Slurm: SHARDS array tasks, one shard each, and a merge job
# that runs once every task has succeeded. Checks first that the binary and the
# scenario are there and readable, here and on a node. See README.md.
set -euo pipefail

usage() {
  cat >&2 <<'EOF'
usage: tools/slurm/submit.sh SCENARIO OUT SHARDS [options]
  Slurm (sbatch) options, for every shard task (the merge job gets them too, on 1 CPU):
    --cpus-per-task N  CPUs of one task; uavsim flies N runs at a time (default 1)
    --partition P, --account A, --qos Q, --time T, --mem M   as sbatch's
    --sbatch OPTION    any other sbatch option, as one word (--sbatch=--exclusive)
    --no-node-check    skip the check, on a node (srun), that the binary runs there
                       and reads the scenario
  uavsim batch options, the same for every shard:
    --runs N, --seed N, --set KEY=VALUE ...
The binary: $UAVSIM, else the uavsim on PATH. Results in OUT/merged, logs in
OUT/slurm/logs; a failed shard resumes with tools/slurm/resume.sh OUT.
EOF
  exit 2
}
fail() {
  echo "submit.sh: error: $*" >&2
  exit 2
}

[[ $# -ge 3 ]] || usage
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=jobs.sh
source "$here/jobs.sh"
scenario_arg="$1" out_arg="$2" SHARDS="$3"
shift 3
[[ "$SHARDS" =~ ^[1-9][0-9]*$ ]] || fail "SHARDS must be a positive whole number, got '$SHARDS'"
# Slurm's largest array (MaxArraySize) is 4000001 tasks; beyond 18 digits bash would overflow.
((${#SHARDS} <= 7 && SHARDS <= 4000000)) || fail "SHARDS must be at most 4000000 (Slurm's largest array), got '$SHARDS'"

cpus=1
slurm_opts=() # partition, account, qos, time, mem: shards, merge and the node check
BATCH_ARGS=() # uavsim batch arguments, quoting kept
SETS=()       # the --set ones, for the checks
extra_opts=() # --sbatch words: sbatch only
node_check=1
runs="" # --runs, when given
take() { # the option's value: after '=' or the next word
  if ((has_value)); then
    shift_by=1
  else
    [[ $# -ge 2 ]] || fail "$opt needs a value"
    value="$2"
    shift_by=2
  fi
}
while [[ $# -gt 0 ]]; do
  opt="$1"
  value=""
  has_value=0
  if [[ "$opt" == --*=* ]]; then
    value="${opt#*=}"
    opt="${opt%%=*}"
    has_value=1
  fi
  case "$opt" in
    --cpus-per-task | -c)
      take "$@"
      [[ "$value" =~ ^[1-9][0-9]*$ ]] || fail "--cpus-per-task must be a positive whole number"
      cpus="$value"
      ;;
    --partition | -p | --account | -A | --qos | -q | --time | -t | --mem)
      take "$@"
      long="$opt"
      case "$opt" in -p) long=--partition ;; -A) long=--account ;; -q) long=--qos ;; -t) long=--time ;; esac
      slurm_opts+=("$long=$value")
      ;;
    --sbatch)
      take "$@"
      extra_opts+=("$value")
      ;;
    --no-node-check)
      node_check=0
      shift_by=1
      ;;
    --runs)
      take "$@"
      [[ "$value" =~ ^[1-9][0-9]{0,17}$ ]] || fail "--runs must be a positive whole number, got '$value'"
      runs="$value"
      BATCH_ARGS+=("$opt" "$value")
      ;;
    --seed)
      take "$@"
      is_uint64 "$value" || fail "--seed must be a whole number in [0, 2^64 - 1], got '$value'"
      BATCH_ARGS+=("$opt" "$value")
      ;;
    --set)
      take "$@"
      BATCH_ARGS+=(--set "$value")
      SETS+=(--set "$value")
      ;;
    --jobs | -j | --shard | --out)
      fail "$opt is set by the scripts (--jobs: --cpus-per-task; --out: OUT/shard_K)"
      ;;
    -h | --help) usage ;;
    *) fail "unknown option '$1' (see tools/slurm/submit.sh --help)" ;;
  esac
  shift "$shift_by"
done
# More shards than runs would queue tasks that fly nothing.
[[ -z "$runs" ]] || ((SHARDS <= runs)) || fail "SHARDS ($SHARDS) is more than --runs ($runs)"
require_slurm sbatch squeue
((!node_check)) || require_slurm srun

UAVSIM="${UAVSIM:-uavsim}"
# A bare name is looked up on PATH, here at submission: the nodes get the full path.
[[ "$UAVSIM" == */* ]] || UAVSIM="$(command -v "$UAVSIM" || true)"
[[ -n "$UAVSIM" ]] ||
  fail "no uavsim binary: set UAVSIM=/path/to/uavsim (e.g. build/release/apps/uavsim) or put uavsim on PATH"
[[ -f "$UAVSIM" && -x "$UAVSIM" ]] || fail "UAVSIM=$UAVSIM is not an executable file"
UAVSIM="$(realpath "$UAVSIM")"
[[ -f "$scenario_arg" && -r "$scenario_arg" ]] || fail "scenario $scenario_arg is not a readable file"
SCENARIO="$(realpath "$scenario_arg")"
OUT="$(realpath -m "$out_arg")"
# The whole batch checked here (scenario, world, meshes, --set values) before anything queues.
"$UAVSIM" validate --quiet "$SCENARIO" "${SETS[@]}" >&2 ||
  fail "$SCENARIO does not load with these --set values (the message above says why)"
# The cluster itself before the files on it: without a controller every srun and sbatch fails.
for c in sbatch srun squeue scontrol; do
  command -v "$c" >/dev/null || fail "$c is not installed: submit from a machine with the Slurm client commands"
done
ping="$(scontrol ping 2>&1)" ||
  fail "no Slurm controller answers (scontrol ping: $(head -n 1 <<<"$ping")); start slurmctld, or submit from a machine whose slurm.conf (SLURM_CONF) names a controller it reaches"

env_file="$OUT/slurm/submit.env"
new_env="$(declare -p UAVSIM SCENARIO SHARDS BATCH_ARGS)"
# Only a batch that was submitted binds OUT (a submission refused by a check did not).
if [[ -f "$OUT/slurm/jobs" && -f "$env_file" && "$(cat "$env_file")" != "$new_env" ]]; then
  fail "$OUT holds another submission ($env_file differs); give another OUT, or resume that one with $here/resume.sh $OUT"
fi
active="$(active_jobs "$OUT")"
[[ -z "$active" ]] || fail "$OUT has jobs queued or running (squeue -j $(awk '{print $1}' <<<"$active" | sort -u | paste -sd, -)); wait for them, or scancel them, or resume with $here/resume.sh $OUT"

if ((node_check)); then
  # The nodes must see the same files: run the binary there on the scenario. When srun cannot
  # even start it (no allocation: partition, account, limits), that, not the files, is the cause.
  check_err="$(mktemp)"
  if ! srun --quiet --job-name=uavsim-check --ntasks=1 --cpus-per-task=1 --immediate=300 \
    "${slurm_opts[@]}" "$UAVSIM" validate --quiet "$SCENARIO" "${SETS[@]}" 2>"$check_err"; then
    cat "$check_err" >&2
    why="$(grep -m1 -E 'Unable to (allocate resources|contact slurm controller)|[Ii]nvalid (partition|account|qos)|Requested node configuration|violates' "$check_err" || true)"
    rm -f "$check_err"
    [[ -z "$why" ]] ||
      fail "srun could not start the check on a node ($why); fix the Slurm options or the cluster, or give --no-node-check to skip this check"
    fail "on a node, $UAVSIM cannot run or cannot read $SCENARIO (srun said why above); put both on a file system every node mounts, or give --no-node-check to skip this check"
  fi
  rm -f "$check_err"
fi

# Only now, every check passed, is anything written into OUT.
mkdir -p "$OUT/slurm/logs" || fail "cannot create $OUT/slurm/logs"
printf '%s\n' "$new_env" >"$env_file"
# What resume.sh submits with.
printf '%s\n' "$(declare -p slurm_opts extra_opts cpus)" >"$OUT/slurm/sbatch.env"

array=$(sbatch --parsable --array="0-$((SHARDS - 1))" --job-name=uavsim-shard \
  --cpus-per-task="$cpus" --output="$OUT/slurm/logs/shard-%A_%a.log" "${slurm_opts[@]}" "${extra_opts[@]}" \
  "$here/shard.sbatch" "$OUT")
array="${array%%;*}"
# A failed or cancelled shard makes afterok unsatisfiable: the merge job is then cancelled
# instead of pending for ever; resume.sh submits a new one.
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --job-name=uavsim-merge --cpus-per-task=1 --output="$OUT/slurm/logs/merge-%j.log" \
  "${slurm_opts[@]}" "${extra_opts[@]}" "$here/merge.sbatch" "$OUT")
merge="${merge%%;*}"
echo "shards $array 0-$((SHARDS - 1))" >>"$OUT/slurm/jobs"
echo "merge $merge" >>"$OUT/slurm/jobs"

echo "shards: job $array (array 0-$((SHARDS - 1)), $cpus CPU each); merge: job $merge"
echo "results: $OUT/merged/{runs.csv,summary.json,report.html}; logs: $OUT/slurm/logs/"
echo "watch:   squeue -j $array,$merge"
echo "if a shard fails or is cancelled, resume it (finished runs are kept) with:"
printf '  %q %q\n' "$here/resume.sh" "$OUT"
