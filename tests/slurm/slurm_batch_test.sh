#!/bin/bash
# A batch on a real single-node Slurm cluster, through tools/slurm/ as its README says:
# starts munged, slurmctld and slurmd (Debian's munge and slurm-wlm) in a temporary
# folder with their own key, config, ports on 127.0.0.1 and state, submits a 4-shard
# batch, cancels one shard mid-way, resumes it, and checks that the merged runs.csv
# is the one a local batch writes (timing columns aside). The daemons are stopped by
# their PIDs when the test ends, failed or not.
#   tests/slurm/slurm_batch_test.sh UAVSIM_BINARY SOURCE_DIR
# Exit 0 passed, 1 failed, 77 skipped (not root or the packages missing; CI=true fails
# instead, since CI must run it).
set -euo pipefail
UAVSIM_BIN="$(realpath "$1")"
SOURCE_DIR="$(realpath "$2")"
RUNS=200 # 50 per shard: a shard flies for a second or more, long enough to cancel it mid-way
SHARDS=4

skip() {
  if [[ "${CI:-}" == true ]]; then
    echo "FAIL: CI must run this test, but: $*" >&2
    exit 1
  fi
  echo "SKIP: $*" >&2
  exit 77
}
[[ "$(id -u)" == 0 ]] || skip "not root: slurmd must run as root to start jobs"
for c in munged munge slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$c" >/dev/null ||
    skip "$c is not installed (apt-get install slurm-wlm munge, or tools/setup.sh)"
done

tmp="$(mktemp -d /tmp/uavsim-slurm-test.XXXXXX)"
chmod 755 "$tmp" # munged wants every folder above its socket searchable by all
pidfiles=("$tmp/slurmd/slurmd.pid" "$tmp/ctld/slurmctld.pid" "$tmp/munge/munged.pid")
passed=0

stop_cluster() {
  set +e
  if [[ -f "$tmp/ctld/slurmctld.pid" ]]; then
    # Our private cluster's jobs only: this SLURM_CONF's controller knows no others.
    mapfile -t ids < <(squeue --noheader --format=%A 2>/dev/null)
    ((${#ids[@]})) && scancel "${ids[@]}" 2>/dev/null
    for _ in $(seq 50); do
      [[ -z "$(squeue --noheader 2>/dev/null)" ]] && break
      sleep 0.2
    done
  fi
  for f in "${pidfiles[@]}"; do
    [[ -f "$f" ]] || continue
    pid="$(cat "$f")"
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  if ((!passed)); then
    for log in "$tmp"/log/*.log "$tmp"/out/slurm/logs/*.log; do
      [[ -f "$log" ]] && { echo "---- $log" >&2; tail -n 30 "$log" >&2; }
    done
  fi
  rm -rf "$tmp"
}
trap stop_cluster EXIT
trap 'exit 1' INT TERM # through the EXIT trap: the daemons are stopped

# Every wait ends by this deadline, well inside CTest's TIMEOUT (300 s), so the test
# stops its daemons itself rather than being killed with them running.
deadline=$((SECONDS + 240))

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.1 s until it succeeds.
wait_for() {
  local seconds="$1" what="$2"
  shift 2
  local end=$((SECONDS + seconds < deadline ? SECONDS + seconds : deadline))
  until "$@"; do
    ((SECONDS < end)) || fail "timed out after ${seconds} s waiting for $what"
    sleep 0.1
  done
}
port_is_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 30000))
    port_is_free "$p" && port_is_free $((p + 1)) && {
      echo "$p"
      return
    }
  done
  fail "no free port pair on 127.0.0.1"
}

# ---- the cluster
mkdir -p "$tmp/munge" "$tmp/sock" "$tmp/ctld" "$tmp/slurmd" "$tmp/log"
chmod 700 "$tmp/munge"
chmod 755 "$tmp/sock"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
socket="$tmp/sock/munge.socket"
munged --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log"
wait_for 10 "munged" test -S "$socket"

port="$(free_port)"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=uavsimtest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/slurmd
SlurmctldPidFile=$tmp/ctld/slurmctld.pid
SlurmdPidFile=$tmp/slurmd/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=2
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -i -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
node_idle() { [[ "$(sinfo --noheader --format=%T 2>/dev/null)" == idle ]]; }
wait_for 30 "the node to come up idle (sinfo)" node_idle
echo "cluster up in $SECONDS s: slurmctld on 127.0.0.1:$port, $(nproc) CPUs"

job_state() { scontrol show job --oneliner "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
rows() { [[ -f "$1" ]] && echo $(($(wc -l <"$1") - 1)) || echo 0; }

# ---- the README's commands, from the source folder
cd "$SOURCE_DIR"
out="$tmp/out"
# Refused before anything queues: no binary, no scenario.
set +e
msg="$(env -u UAVSIM PATH=/usr/bin:/bin tools/slurm/submit.sh scenarios/batch_forest.yaml "$out" 4 2>&1)"
code=$?
set -e
[[ $code == 2 && "$msg" == *"no uavsim binary"* ]] || fail "submit.sh without a binary: exit $code, '$msg'"
set +e
msg="$(UAVSIM="$UAVSIM_BIN" tools/slurm/submit.sh scenarios/no_such.yaml "$out" 4 2>&1)"
code=$?
set -e
[[ $code == 2 && "$msg" == *"scenarios/no_such.yaml is not a readable file"* ]] ||
  fail "submit.sh with a missing scenario: exit $code, '$msg'"
[[ -z "$(squeue --noheader)" ]] || fail "a refused submission queued a job"

started=$SECONDS
submitted="$(UAVSIM="$UAVSIM_BIN" tools/slurm/submit.sh scenarios/batch_forest.yaml "$out" $SHARDS \
  --runs $RUNS --set "scenario.name=my forest")"
echo "$submitted"
array="$(sed -n 's/^shards: job \([0-9]*\) .*/\1/p' <<<"$submitted")"
merge="$(sed -n 's/.*; merge: job \([0-9]*\)$/\1/p' <<<"$submitted")"
resume_command="$(tail -n 1 <<<"$submitted")"
[[ -n "$array" && -n "$merge" ]] || fail "submit.sh printed no job ids"
[[ "$resume_command" == *"tools/slurm/resume.sh $out" ]] || fail "no resume command: '$resume_command'"

# What resume.sh sees as active: the merge job waits for its dependency right now.
# shellcheck source=/dev/null
source tools/slurm/jobs.sh
active="$(active_jobs "$out")"
echo "active: $(paste -sd';' <<<"$active")"
grep -qx "$merge N/A uavsim-merge" <<<"$active" || fail "active_jobs does not list the merge job"
grep -q "^$array [0-3] uavsim-shard$" <<<"$active" || fail "active_jobs lists no shard task"

# Cancel shard 0 once it has flown a few of its runs.
shard0="$out/shard_0/runs.csv"
started_flying() { (($(rows "$shard0") >= 3)); }
wait_for 60 "shard 0 to fly 3 runs" started_flying
scancel "${array}_0"
shard_gone() { [[ "$(job_state "${array}_0")" == CANCELLED ]]; }
wait_for 30 "shard 0 to be cancelled" shard_gone
shards_done() { [[ -z "$(squeue --noheader --jobs="$array" 2>/dev/null)" ]]; }
wait_for 120 "shards 1 to 3" shards_done
kept="$(rows "$shard0")"
echo "shard 0 cancelled with $kept of $((RUNS / SHARDS)) runs in its runs.csv"
((kept < RUNS / SHARDS)) || fail "shard 0 finished before it was cancelled: nothing was resumed"
[[ ! -f "$out/shard_0/summary.json" ]] || fail "the cancelled shard wrote summary.json"
for k in 1 2 3; do
  [[ "$(job_state "${array}_$k")" == COMPLETED ]] || fail "shard $k: $(job_state "${array}_$k")"
done
merge_cancelled() { [[ "$(job_state "$merge")" == CANCELLED ]]; }
wait_for 30 "the merge job to be cancelled (its dependency can no longer be met)" merge_cancelled
[[ ! -e "$out/merged" ]] || fail "merged although a shard was cancelled"

# A shard that is not one of the batch's is refused, nothing submitted.
set +e
msg="$(tools/slurm/resume.sh "$out" 4 2>&1)"
code=$?
set -e
[[ $code == 2 && "$msg" == *"shard '4' is not one of 0..3"* ]] || fail "resume.sh 4: exit $code, '$msg'"
# The command submit.sh printed, with a time limit of its own (as after a timeout).
resumed="$(eval "$resume_command --time=7")"
echo "$resumed"
merge2="$(sed -n 's/^merge: job \([0-9]*\).*/\1/p' <<<"$resumed")"
array2="$(sed -n 's/^shards: job \([0-9]*\) (array 0)$/\1/p' <<<"$resumed")"
[[ -n "$array2" ]] || fail "resume.sh did not resubmit shard 0 alone"
scontrol show job --oneliner "$array2" | grep -q 'TimeLimit=00:07:00 ' ||
  fail "resume.sh --time=7 did not reach sbatch: $(scontrol show job --oneliner "$array2" | grep -o 'TimeLimit=[^ ]*')"
merge_finished() { [[ "$(job_state "$merge2")" =~ ^(COMPLETED|FAILED|CANCELLED|TIMEOUT)$ ]]; }
wait_for 120 "the merge job" merge_finished
[[ "$(job_state "$merge2")" == COMPLETED ]] || fail "merge job: $(job_state "$merge2")"
echo "on Slurm: $((SECONDS - started)) s from submission to merged"

# Logs under OUT, none in the submission folder.
[[ -z "$(find "$SOURCE_DIR" -maxdepth 1 \( -name 'slurm-*.out' -o -name 'uavsim-*.log' \))" ]] ||
  fail "logs were written into the submission folder"
(($(find "$out/slurm/logs" -name 'shard-*.log' | wc -l) == SHARDS + 1)) ||
  fail "expected $((SHARDS + 1)) shard logs in $out/slurm/logs"
# The --set with a space reached every shard as one argument.
grep -q '"scenario.name=my forest"' "$out/merged/manifest.json" || fail "the --set lost its quoting"

# ---- the same batch on this machine
local_start=$SECONDS
"$UAVSIM_BIN" batch scenarios/batch_forest.yaml --runs $RUNS --set "scenario.name=my forest" \
  --jobs 2 --out "$tmp/local" --quiet >/dev/null
echo "the local batch: $((SECONDS - local_start)) s"
# Timing columns (docs/batch.md) blanked; no timing column lies after a quoted cell.
without_timing() {
  awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i)
      if ($i ~ /^(planning\.time_ms|flight\.wall_time_s|flight\.real_time_factor|control\.step_time_us_mean|control\.step_time_us_max)$/) t[i] = 1 }
    { for (i in t) $i = ""; print }' "$1"
}
(($(rows "$out/merged/runs.csv") == RUNS)) || fail "merged runs.csv has $(rows "$out/merged/runs.csv") rows"
if ! diff <(without_timing "$out/merged/runs.csv") <(without_timing "$tmp/local/runs.csv") >"$tmp/diff"; then
  head -c 2000 "$tmp/diff" >&2
  fail "the merged runs.csv differs from the local batch's"
fi
[[ "$(without_timing "$out/merged/runs.csv" | md5sum)" != "$(md5sum <"$out/merged/runs.csv")" ]] ||
  fail "no timing column was blanked: the comparison is not what it says"
echo "merged runs.csv ($RUNS runs) equals the local batch's, timing columns aside"
passed=1
