#!/usr/bin/env bash
# A real Slurm on this machine: installs Debian's slurm-wlm and munge when they are missing,
# starts a single-node cluster (Util/singleNodeSlurm.sh: munged, slurmctld and slurmd on
# loopback, with a generated slurm.conf and munge key, all in WORK), submits a small sweep
# through Make/sweep.sh --slurm (2 settings × 2 seeds × 30 s, since PLAYING starts at about
# 20 s; one match a task: a 4-task job array and a merge job after it), waits for it, checks
# the merged reports and table, and compares one point's merged report with the same matches
# played by one simmatch run. Stops the daemons it started, by their pids.
#   slurmTest.sh BUILD_DIR WORK
# Exit 77 (skipped) where Slurm is missing and cannot be installed (not root, no apt-get).
set -euo pipefail
build="$1" work="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
started=$(date +%s)

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null || ! command -v jq >/dev/null; then
  if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null; then
    echo "slurmTest: slurm-wlm and munge are not installed and cannot be installed here" >&2
    exit 77
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge jq >/dev/null
fi
rm -rf "$work"

trap '"$root/Util/singleNodeSlurm.sh" stop "$work"' EXIT
"$root/Util/singleNodeSlurm.sh" start "$work"
export SLURM_CONF="$work/slurm.conf"
echo "slurmTest: cluster up after $(($(date +%s) - started)) s"

cat >"$work/sweep.json" <<JSON
{
  "name": "slurm-test",
  "parameters": {"SelfLocator.useOrientationPDF": [true, false]},
  "scenes": ["Scenes/Lab2012.json"], "scenarios": ["Default"],
  "firstSeed": 1, "seeds": 2, "duration": 30, "players": 1,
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
