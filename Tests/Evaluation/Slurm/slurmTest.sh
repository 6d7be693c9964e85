#!/usr/bin/env bash
# A real Slurm on this machine: installs Debian's slurm-wlm and munge when they are missing,
# starts a single-node cluster (munged, slurmctld and slurmd on loopback, with a generated
# slurm.conf and munge key, all in WORK), submits a small sweep through Make/sweep.sh --slurm
# (2 settings × 2 seeds × 20 s, one match a task: a 4-task job array and a merge job after it),
# waits for it, checks the merged reports and table, and compares one point's merged report
# with the same matches played by one simmatch run. Stops the daemons it started, by their pids.
#   slurmTest.sh BUILD_DIR WORK
# Exit 77 (skipped) where Slurm is missing and cannot be installed (not root, no apt-get).
set -euo pipefail
build="$1" work="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
started=$(date +%s)

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null; then
    echo "slurmTest: slurm-wlm and munge are not installed and cannot be installed here" >&2
    exit 77
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi
[ "$(id -u)" -eq 0 ] || { echo "slurmTest: the single-node cluster runs its daemons as root" >&2; exit 77; }

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log}
pids=()
stop() {
  # Only what this test started: its jobs, then its daemons by their pid files.
  [ -f "$work/slurm.conf" ] && SLURM_CONF="$work/slurm.conf" scancel --quiet --name=slurm-test 2>/dev/null || true
  for f in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
}
trap stop EXIT

# munge: a key of our own and a socket in WORK, so that no system munged is needed or disturbed.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
chmod 700 "$work/munge"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"

# Ports of our own (free ones near a number from our pid), so that a second cluster does not collide.
port() {
  local p=$1
  while ss -ltn 2>/dev/null | awk '{print $4}' | grep -q ":$p\$"; do p=$((p + 1)); done
  echo "$p"
}
ctld_port=$(port $((20000 + ($$ % 20000))))
slurmd_port=$(port $((ctld_port + 1)))
host="$(hostname -s)"
cpus="$(nproc)"
cat >"$work/slurm.conf" <<CONF
ClusterName=tessera-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
/usr/sbin/slurmctld -f "$work/slurm.conf"
/usr/sbin/slurmd -f "$work/slurm.conf"
for ((i = 0; i < 60; i++)); do
  state="$(sinfo -h -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { echo "slurmTest: the node is '$state', not idle; logs in $work/log" >&2; exit 1; }
echo "slurmTest: cluster up after $(($(date +%s) - started)) s"

cat >"$work/sweep.json" <<JSON
{
  "name": "slurm-test",
  "parameters": {"SelfLocator.useOrientationPDF": [true, false]},
  "scenes": ["Scenes/Lab2012.json"], "scenarios": ["Default"],
  "firstSeed": 1, "seeds": 2, "duration": 20, "players": 1,
  "metric": "all.correctShare", "better": "higher",
  "matchesPerTask": 1, "cpusPerTask": 1
}
JSON
cd "$root"
TESSERA_SKIP_SETUP=1 TESSERA_BUILD="$build" Make/sweep.sh "$work/sweep.json" --out "$work/sweep" --slurm --wait
echo "slurmTest: sweep done after $(($(date +%s) - started)) s"

fail() { echo "slurmTest: $*" >&2; exit 1; }
table="$work/sweep/sweep.json"
[ -f "$table" ] || fail "no $table"
[ "$(jq '.rows | length' "$table")" = 2 ] || fail "the table has not 2 rows"
for r in 0 1; do
  [ "$(jq ".rows[$r].pooled.n" "$table")" = 2 ] || fail "row $r: not 2 matches"
  [ "$(jq ".rows[$r].failed + .rows[$r].missing" "$table")" = 0 ] || fail "row $r: failed or missing matches"
done
[ "$(jq -r '.best | keys[0]' "$table")" = SelfLocator.useOrientationPDF ] || fail "no best setting"
# Four tasks ran as one job array, each its own block.
[ "$(ls "$work"/sweep/slurm/task-*.out | wc -l)" = 4 ] || fail "not 4 array task logs"
for p in 0 1; do
  [ "$(ls -d "$work"/sweep/points/$p/shard-*-of-2 | wc -l)" = 2 ] || fail "point $p: not 2 shards"
done
# Point 0's merged report is what one simmatch run of its matches reports.
mapfile -t arguments < <(jq -r '.points[0].arguments[]' "$work/sweep/plan.json")
"$build/bin/simmatch" "${arguments[@]}" --out "$work/direct" >/dev/null
cmp "$work/sweep/points/0/report.json" "$work/direct/report.json" || fail "point 0: merged report differs from one run's"
echo "slurmTest: passed in $(($(date +%s) - started)) s"
