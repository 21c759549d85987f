#!/usr/bin/env bash
# A sweep on a real Slurm (docs/sweep.md sec. 6): a single-node cluster on this machine (munged,
# slurmctld and slurmd as root, loopback addresses, no cgroups), the study submitted as a job
# array written by `cdprsim sweep slurm`, waited for (bounded), merged and compared byte for byte
# with the same study run locally. The daemons are always stopped (trap), their logs printed on
# failure. Usage: tests/slurm/run-slurm-test.sh [CDPRSIM]   (default build/cdprsim)
# Exit 0 ok, 1 a mismatch or a failure, 77 skipped (not root, or Slurm/munge not installed).
set -euo pipefail
cd "$(dirname "$0")/../.."
cdprsim=$(realpath "${1:-build/cdprsim}")
timeout_s=${SLURM_TEST_TIMEOUT:-120}

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm-test: skipped: the daemons run as root here (run as root, e.g. in CI)"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch sinfo; do
  if ! command -v "$tool" >/dev/null; then
    echo "slurm-test: skipped: $tool missing (scripts/install-deps.sh installs slurm-wlm, munge)"
    exit 77
  fi
done

work=$(mktemp -d /tmp/cdprsim-slurm-XXXXXX)
chmod 700 "$work"
pids=()
ok=0
cleanup() {
  # the job steps end just after the array: let slurmd reap them before it stops
  if [ ${#pids[@]} -ge 3 ]; then
    for _ in $(seq 50); do pgrep -P "${pids[2]}" >/dev/null || break; sleep 0.1; done
  fi
  # stop the daemons this script started, by their process ids, newest first
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$ok" -ne 1 ]; then
    for log in "$work"/*.log "$work"/sweep/slurm-*.out; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 40 "$log"; }
    done
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a fresh key and its own socket, so nothing of the machine's is used or changed
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge.key"
munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munged.seed" \
  >"$work/munged.out.log" 2>&1 &
pids+=($!)

cpus=$(nproc)
[ "$cpus" -gt 2 ] && cpus=2
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=cdprsim-ci
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=${SLURM_TEST_PORT:-6817}
SlurmdPort=$(( ${SLURM_TEST_PORT:-6817} + 1 ))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$work/slurm.conf"

for _ in $(seq 50); do [ -S "$work/munge.socket" ] && break; sleep 0.1; done
slurmctld -D -c -f "$SLURM_CONF" >"$work/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$work/slurmd.out.log" 2>&1 &
pids+=($!)

# the node must come up idle
deadline=$((SECONDS + 30))
until [ "$(sinfo -h -N -o %T 2>/dev/null | head -n 1)" = "idle" ]; do
  if [ $SECONDS -ge $deadline ]; then echo "slurm-test: the node did not come up"; exit 1; fi
  sleep 0.5
done
echo "slurm-test: single-node cluster up ($cpus CPUs): $(sinfo -h -o '%P %a %D %T')"

# the issue's study: carrier mass x kp on the paper case, 4 runs in 2 array tasks
cat > "$work/study.yaml" <<'STUDY'
schema_version: 1
name: slurm-ci
base: cpr-a
parameters:
  model.carrier.mass: [18.0, 22.0]
  controller.kp: {range: [300, 500], count: 2}
metrics: [carrier_error_max, tension_min, voltage_max]
STUDY
"$cdprsim" sweep slurm "$work/study.yaml" --shards 2 --out "$work/sweep" --time 5
grep -q '^#SBATCH --array=1-2$' "$work/sweep/sweep.sbatch"
timeout "$timeout_s" sbatch --wait --quiet "$work/sweep/sweep.sbatch" || {
  echo "slurm-test: the job array failed or took over ${timeout_s} s"
  exit 1
}
"$cdprsim" sweep merge "$work/sweep/shard-1" "$work/sweep/shard-2" --out "$work/merged"
"$cdprsim" sweep "$work/study.yaml" --out "$work/local" --jobs 2
if ! cmp "$work/local/results.csv" "$work/merged/results.csv"; then
  diff "$work/local/results.csv" "$work/merged/results.csv" || true
  echo "slurm-test: the Slurm table differs from the local one"
  exit 1
fi
cmp "$work/local/index.json" "$work/merged/index.json"
echo "slurm-test: ok: the job array's merged table equals the local run byte for byte" \
  "($(($(wc -l < "$work/local/results.csv") - 1)) runs)"
ok=1
