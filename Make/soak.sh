#!/usr/bin/env bash
# The soak (issue 20): MINUTES simulated minutes of Hall2024, 5 robots a team, with the scene's
# falls and penalties and the ambiguity events (mirror kidnaps, restarts, turned get-ups), every
# robot's blackboard searched for NaN and infinity each frame (simmatch --check-finite). The
# match's memory (the resident set of simmatch and its match process) is sampled every SAMPLE
# seconds of wall time into OUT/rss.csv.
#   Make/soak.sh [MINUTES] [OUT] [SAMPLE]     (defaults: 60, Build/Soak, 10)
# Exit 0 when the match ends normally, no number was NaN or infinite, and memory is flat:
# from the end of the first quarter of the samples to the last, the resident set grows by
# less than the per-frame records the match keeps for its statistics (RobotFrame, ~72 bytes a
# robot and frame, so 1.3 MB a simulated minute; twice that allowed) plus 32 MB.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
minutes="${1:-60}"
out="${2:-$TESSERA_BUILD/Soak}"
sample="${3:-10}"
simmatch="$TESSERA_BUILD/bin/simmatch"
[ -x "$simmatch" ] || { echo "soak: no $simmatch; build first (Make/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
cd "$TESSERA_ROOT"

seconds=$((minutes * 60))
echo "soak: $minutes simulated minutes of Hall2024, 5 a team, --ambiguity --check-finite, into $out"
start=$(date +%s)
"$simmatch" --scene Scenes/Hall2024.json --duration "$seconds" --seed 1 --jobs 1 --ambiguity --check-finite \
  --out "$out" >"$out/simmatch.txt" 2>&1 &
pid=$!

# The resident set of simmatch and its children (the match runs in a process of its own), in kB.
rss() {
  local total=0 p
  for p in $1 $(pgrep -P "$1" || true); do
    # A process that has just ended (a zombie) has no VmRSS line: it counts 0, like one that is gone.
    total=$((total + $(awk '/^VmRSS:/ {rss = $2} END {print rss + 0}' "/proc/$p/status" 2>/dev/null || echo 0)))
  done
  echo "$total"
}
echo "wall_s,rss_kB" >"$out/rss.csv"
while kill -0 "$pid" 2>/dev/null; do
  echo "$(($(date +%s) - start)),$(rss "$pid")" >>"$out/rss.csv"
  sleep "$sample"
done
status=0
wait "$pid" || status=$?
wall=$(($(date +%s) - start))
if [ "$status" -ne 0 ]; then
  echo "soak: simmatch failed (exit status $status) after $wall s:" >&2
  tail -20 "$out/simmatch.txt" >&2
  exit 1
fi

python3 - "$out" "$minutes" "$wall" <<'PY'
import csv, json, statistics, sys
out, minutes, wall = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
samples = [(float(r["wall_s"]), int(r["rss_kB"]) / 1024) for r in csv.DictReader(open(out + "/rss.csv")) if int(r["rss_kB"]) > 0]
match = json.load(open(out + "/match-1/match.json"))
counts = {}
for e in match["events"]:
    counts[e["type"]] = counts.get(e["type"], 0) + 1
robots = len(match["robots"])
print(f"soak: {minutes:g} simulated minutes ({match['simulatedTime']:.0f} s) of {robots} robots in {wall:.0f} s of wall time"
      f" ({match['simulatedTime'] / wall:.2f}x real time); no NaN or infinity on any blackboard in any frame")
print("soak: referee events: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
if len(samples) < 8:
    print(f"soak: only {len(samples)} memory samples; too few to judge memory (run longer or sample more often)")
    sys.exit(0)
quarter = len(samples) // 4
settled = statistics.mean(s[1] for s in samples[quarter:2 * quarter])
last = statistics.mean(s[1] for s in samples[-quarter:])
peak = max(s[1] for s in samples)
# The records the match keeps (72 bytes a robot and frame at 30 Hz) over the time between the two windows.
span = (samples[-1][0] - samples[quarter][0]) / wall * match["simulatedTime"]
allowed = 2 * 72 * 30 * robots * span / 2**20 + 32
print(f"soak: resident set {len(samples)} samples every ~{samples[1][0] - samples[0][0]:.0f} s: second quarter mean {settled:.1f} MB,"
      f" last quarter mean {last:.1f} MB (growth {last - settled:+.1f} MB, allowed {allowed:.1f} MB), peak {peak:.1f} MB;"
      f" {out}/rss.csv")
if last - settled > allowed:
    print("soak: FAILED: memory grows", file=sys.stderr)
    sys.exit(1)
print("soak: PASSED")
PY
