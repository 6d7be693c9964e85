#!/usr/bin/env bash
# A parameter sweep of simulated matches (format: README, "Parameter sweeps"):
#   Make/sweep.sh SWEEP.json [--out DIR] [--slurm [--wait]]
# plans it (simsweep plan: every setting checked first), then
#   locally:  plays the tasks one after another, each simmatch on all the CPUs it may use,
#             and merges (simsweep merge): DIR/sweep.md, the results table and best setting;
#   --slurm:  submits DIR/slurm/tasks.sbatch (a job array, one task a block of matches) and
#             DIR/slurm/merge.sbatch after it (--dependency=afterany, so that a failed task
#             leaves the others' results to merge); --wait waits for both and prints the table.
# Re-running resumes: each task keeps the matches it has finished (simmatch --resume).
# Set TESSERA_SKIP_SETUP=1 to skip the set-up check (e.g. on a cluster's login node, where
# the build was made beforehand).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage="usage: Make/sweep.sh SWEEP.json [--out DIR] [--slurm [--wait]]"
sweep="" out="" slurm=0 wait=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || { echo "sweep.sh: --out needs a folder" >&2; exit 2; }; out="$2"; shift 2 ;;
    --slurm) slurm=1; shift ;;
    --wait) wait=1; shift ;;
    -h|--help) echo "$usage"; exit 0 ;;
    -*) echo "sweep.sh: unknown option '$1'; $usage" >&2; exit 2 ;;
    *) [ -z "$sweep" ] || { echo "sweep.sh: one SWEEP.json only; $usage" >&2; exit 2; }; sweep="$1"; shift ;;
  esac
done
[ -n "$sweep" ] || { echo "$usage" >&2; exit 2; }
[ "${TESSERA_SKIP_SETUP:-0}" = 1 ] || "$TESSERA_ROOT/Make/setup.sh" >/dev/null
cd "$TESSERA_ROOT"
simsweep="$TESSERA_BUILD/bin/simsweep"
plan_args=(plan "$sweep")
[ -z "$out" ] || plan_args+=(--out "$out")
planned="$("$simsweep" "${plan_args[@]}")"
echo "$planned"
tasks="$(sed -n 's/^tasks //p' <<<"$planned")"
dir="$(dirname "$(sed -n 's/^plan //p' <<<"$planned")")"

if [ "$slurm" = 0 ]; then
  status=0
  for ((i = 0; i < tasks; i++)); do
    echo "sweep.sh: task $((i + 1)) of $tasks"
    "$simsweep" task "$dir" "$i" || status=$?
  done
  "$simsweep" merge "$dir"
  exit "$status"
fi

command -v sbatch >/dev/null || { echo "sweep.sh: --slurm: no sbatch on this machine" >&2; exit 2; }
array="$(sbatch --parsable "$dir/slurm/tasks.sbatch")"
array="${array%%;*}" # "jobid;cluster" on multi-cluster set-ups
merge="$(sbatch --parsable --dependency="afterany:$array" "$dir/slurm/merge.sbatch")"
merge="${merge%%;*}"
echo "sweep.sh: submitted job array $array ($tasks tasks) and merge job $merge; logs in $dir/slurm"
[ "$wait" = 1 ] || exit 0
while [ -n "$(squeue -h -j "$array,$merge" -o %i 2>/dev/null)" ]; do
  sleep 2
done
[ -f "$dir/sweep.md" ] || { echo "sweep.sh: the merge job wrote no $dir/sweep.md (see $dir/slurm/merge.out)" >&2; exit 2; }
cat "$dir/sweep.md"
