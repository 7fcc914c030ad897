#!/usr/bin/env bash
# Runs a small study through a real single-node Slurm on this (Debian) machine and checks that
# its summary matches a local run of the same study.
#
# As root: installs slurm-wlm and munge (apt-get), writes a single-node slurm.conf
# (NodeName=localhost with this machine's CPUs, proctrack/linuxproc, no task plugin, no cgroup),
# creates a munge key, starts munged, slurmctld and slurmd, submits the job array and collect
# job that `curvefast study FILE --slurm` wrote, polls squeue until they are gone, and compares
# summary.csv with `curvefast study` run locally. The daemons it started are stopped at the end.
#
# Usage: tests/slurm/run.sh [path/to/curvefast]   (default: target/release/curvefast, built if absent)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)

if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null 2>&1; then exec sudo -E "$0" "$@"; fi
  echo "tests/slurm/run.sh: must run as root (installs and starts Slurm)" >&2; exit 1
fi

EXE=${1:-$ROOT/target/release/curvefast}
if [ ! -x "$EXE" ]; then cargo build --release --bin curvefast; fi
EXE=$(readlink -f "$EXE")

if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

WORK=$(mktemp -d /tmp/curvefast-slurm.XXXXXX)
chmod 755 "$WORK"
PIDS=()
KEEP=${KEEP_SLURM_WORK:-}
cleanup() {
  # Stop the daemons this script started (by their pid files), slurmd first, then the work dir.
  local i
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
    if [ -f "${PIDS[$i]}" ]; then kill "$(cat "${PIDS[$i]}")" 2>/dev/null || true; fi
  done
  sleep 1
  if [ -z "$KEEP" ]; then rm -rf "$WORK"; fi
}
trap cleanup EXIT

# munge: a fresh key and a daemon of our own (its socket in our directory).
mkdir -p "$WORK/munge"
chown munge:munge "$WORK/munge"
chmod 755 "$WORK/munge"
KEY=$WORK/munge/munge.key
if command -v mungekey >/dev/null 2>&1; then mungekey --create --keyfile="$KEY" --force; else
  dd if=/dev/urandom of="$KEY" bs=1 count=1024 status=none; fi
chown munge:munge "$KEY"; chmod 400 "$KEY"
SOCK=$WORK/munge/munge.socket.2
runuser -u munge -- /usr/sbin/munged --key-file="$KEY" --socket="$SOCK" \
  --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/munge/munged.log" --seed-file="$WORK/munge/munged.seed"
PIDS+=("$WORK/munge/munged.pid")

# Slurm: one node, this machine's CPUs as slurmd sees them.
NODE=$(slurmd -C | head -1 | sed -e 's/^NodeName=[^ ]*/NodeName=localhost/' -e 's/ UpTime=.*//')
NCPU=$(nproc)
mkdir -p "$WORK/spool/ctld" "$WORK/spool/d" "$WORK/log"
CONF=$WORK/slurm.conf
cat > "$CONF" <<EOF
ClusterName=curvefast-ci
SlurmctldHost=localhost
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCK
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
StateSaveLocation=$WORK/spool/ctld
SlurmdSpoolDir=$WORK/spool/d
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
$NODE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$CONF
slurmctld -c -f "$CONF"
PIDS+=("$WORK/slurmctld.pid")
sleep 2
slurmd -N localhost -f "$CONF"
PIDS+=("$WORK/slurmd.pid")

state=""
for _ in $(seq 1 60); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null | head -1 || true)
  case "$state" in idle|mixed|allocated) break ;; down*|drain*) scontrol update nodename=localhost state=resume || true ;; esac
  sleep 1
done
if [ "$state" != idle ] && [ "$state" != mixed ] && [ "$state" != allocated ]; then
  echo "slurm node did not come up (state '$state')" >&2
  tail -20 "$WORK/log/slurmctld.log" "$WORK/log/slurmd.log" >&2 || true
  exit 1
fi
echo "slurm up: $NODE ($NCPU CPUs)"

# The study: Test13's turbine, steady wind at two speeds, blade mass x 1.1; short runs.
study() {
  cat <<EOF
title = "Slurm CI study"
base = "$ROOT/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst"
discard = 5.0
[set]
ADAMSPrep = 1
TMax = 15.0
TStart = 0.0
[wind]
speeds = [8, 12, 16]
steady = true
[[channel]]
name = "RootMyc1"
m = 10
[[vary]]
name = "Blade mass"
what = "column"
file = "blade"
column = "BMassDen"
factors = [0.9, 1.1]
EOF
}
mkdir -p "$WORK/slurm-study" "$WORK/local-study"
study > "$WORK/slurm-study/ci.toml"
study > "$WORK/local-study/ci.toml"

"$EXE" study "$WORK/slurm-study/ci.toml" --slurm --partition ci
SDIR=$WORK/slurm-study/ci-runs/slurm
JID=$(sbatch --parsable "$SDIR/cases.sbatch"); JID=${JID%%;*}
CID=$(sbatch --parsable --dependency=afterany:"$JID" "$SDIR/collect.sbatch"); CID=${CID%%;*}
echo "submitted case array $JID and collect job $CID"
for i in $(seq 1 900); do
  if [ -z "$(squeue -h -j "$JID,$CID" -o %i 2>/dev/null)" ]; then break; fi
  if [ $((i % 15)) = 0 ]; then squeue -h -o '%i %T %R' | head -5; fi
  sleep 2
done
if [ -n "$(squeue -h -j "$JID,$CID" -o %i 2>/dev/null)" ]; then
  echo "jobs still queued after 30 min" >&2; squeue >&2; exit 1
fi
cat "$SDIR/collect.log"
SUM=$WORK/slurm-study/ci-runs/summary.csv
[ -s "$SUM" ] || { echo "no summary from the Slurm collect job" >&2; tail -5 "$SDIR"/case-*.log >&2; exit 1; }
n=$(ls "$SDIR"/case-*.log | wc -l)
[ "$n" = 9 ] || { echo "expected 9 case logs, found $n" >&2; exit 1; }

"$EXE" study "$WORK/local-study/ci.toml" -q
if ! diff "$SUM" "$WORK/local-study/ci-runs/summary.csv"; then
  echo "the Slurm study's summary differs from the local run's" >&2; exit 1
fi
echo "slurm study OK: summary matches the local run"
cat "$SUM"
