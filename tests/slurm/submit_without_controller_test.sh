#!/bin/bash
# tools/slurm/submit.sh on a machine with the Slurm client commands but no controller that
# answers (a slurm.conf naming a port nothing listens on): refused with exit 2, saying that no
# controller answers (not blaming the shared file system), and nothing written into OUT.
#   tests/slurm/submit_without_controller_test.sh UAVSIM_BINARY SOURCE_DIR
# Exit 0 passed, 1 failed, 77 skipped (the client commands missing; CI=true fails instead).
set -euo pipefail
UAVSIM_BIN="$(realpath "$1")"
SOURCE_DIR="$(realpath "$2")"

for c in sbatch srun squeue scontrol; do
  if ! command -v "$c" >/dev/null; then
    [[ "${CI:-}" == true ]] && { echo "FAIL: CI must run this test, but $c is missing" >&2; exit 1; }
    echo "SKIP: $c is not installed (apt-get install slurm-client)" >&2
    exit 77
  fi
done
tmp="$(mktemp -d /tmp/uavsim-slurm-nocontroller.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# A port nothing listens on: bound by this shell's python for a moment, then freed.
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=unreachable
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
AuthType=auth/none
MessageTimeout=2
NodeName=localhost CPUs=1 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES State=UP
CONF

out="$tmp/out"
set +e
msg="$(cd "$tmp" && SLURM_CONF="$tmp/slurm.conf" UAVSIM="$UAVSIM_BIN" \
  bash "$SOURCE_DIR/tools/slurm/submit.sh" "$SOURCE_DIR/scenarios/batch_forest.yaml" "$out" 2 \
  --runs 4 2>&1)"
code=$?
set -e
[[ $code == 2 ]] || fail "exit $code, expected 2: $msg"
[[ "$msg" == *"no Slurm controller answers"* ]] || fail "the message does not say the controller is unreachable: $msg"
[[ "$msg" != *"file system"* ]] || fail "the message blames the file system: $msg"
[[ ! -e "$out" ]] || fail "the refused submission left $(find "$out" | tr '\n' ' ')"
echo "passed"
