#!/usr/bin/env bash
# A Slurm cluster of this one machine, all of it in WORK: munged with a key of its own, slurmctld
# and slurmd on loopback with a generated slurm.conf, on free ports. For the Slurm test and for
# measuring sweeps without a cluster.
#   Util/singleNodeSlurm.sh start WORK   # then: export SLURM_CONF=WORK/slurm.conf
#   Util/singleNodeSlurm.sh stop WORK    # cancels its jobs, stops the daemons it started (by pid file)
# Runs the daemons as root (Debian's Slurm 22.05 on one node: proctrack/linuxproc, task/none,
# select/cons_tres). Exit 77 where slurm-wlm or munge is missing or this is not root.
set -euo pipefail
command="${1:-}" work="${2:-}"
[ -n "$work" ] && { [ "$command" = start ] || [ "$command" = stop ]; } ||
  { echo "usage: Util/singleNodeSlurm.sh start|stop WORK" >&2; exit 2; }
work="$(mkdir -p "$work" && cd "$work" && pwd)"

if [ "$command" = stop ]; then
  [ -f "$work/slurm.conf" ] && SLURM_CONF="$work/slurm.conf" timeout 10 scancel --quiet --user=root 2>/dev/null || true
  for f in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
    rm -f "$f"
  done
  exit 0
fi

for program in munged slurmctld slurmd sbatch; do
  command -v "$program" >/dev/null || { echo "singleNodeSlurm: no $program (apt-get install slurm-wlm munge)" >&2; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "singleNodeSlurm: the daemons run as root" >&2; exit 77; }
rm -rf "$work"/{munge,state,spool,log}
mkdir -p "$work"/{munge,state,spool,log}

# munge: a key and a socket of our own, so that no system munged is needed or disturbed.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 700 "$work/munge"
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"

# Free ports near a number from our pid, so that two such clusters do not collide.
port() {
  local p=$1
  while ss -ltn 2>/dev/null | awk '{print $4}' | grep -q ":$p\$"; do p=$((p + 1)); done
  echo "$p"
}
ctld_port=$(port $((20000 + ($$ % 20000))))
slurmd_port=$(port $((ctld_port + 1)))
host="$(hostname -s)"
cat >"$work/slurm.conf" <<CONF
ClusterName=tessera-single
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
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=single Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
/usr/sbin/slurmctld -f "$work/slurm.conf"
/usr/sbin/slurmd -f "$work/slurm.conf"
state=""
for ((i = 0; i < 60; i++)); do
  state="$(sinfo -h -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { echo "singleNodeSlurm: the node is '$state', not idle; logs in $work/log" >&2; exit 1; }
echo "singleNodeSlurm: up; export SLURM_CONF=$work/slurm.conf"
