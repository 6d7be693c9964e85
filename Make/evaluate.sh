#!/usr/bin/env bash
# Plays the venue suite (Scenes/Suite.json) for the Compass and NoCompass scenarios with
# ambiguity events on (simmatch --ambiguity: mirror kidnaps, restarts, turned get-ups), the
# same seeds on every venue, and writes one table, venue x scenario x metric (suitereport):
#   Make/evaluate.sh [--seeds K] [--duration S] [--players N] [--out DIR] [--suite FILE] [--jobs J]
#   --seeds     matches a venue and scenario, seeds 1..K (default 2)
#   --duration  simulated s a match (default 120: PLAYING starts after 18 s of INITIAL, READY, SET)
#   --players   robots a team (default 2)
#   --out       default Build/Release/Reports/Suite: DIR/<venue>/{Compass,NoCompass}/report.*,
#               DIR/suite.md and DIR/suite.json
#   --suite     default Scenes/Suite.json
#   --jobs      matches at once (default: the cores)
# The defaults take about 32 minutes of 2 cores: 56 matches (14 venues) of 120 s with 4 robots, each
# about 68 CPU-s (measured: 34 CPU-s for 60 s of Lab2012 with 4 robots, 18 CPU-s with 2).
# A venue whose reports are already in DIR with the same options is not played again
# (delete DIR to start over); so an interrupted run picks up where it stopped.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

seeds=2 duration=120 players=2 jobs="$TESSERA_JOBS"
out="$TESSERA_BUILD/Reports/Suite" suite="$TESSERA_ROOT/Scenes/Suite.json"
fail() { echo "evaluate: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || fail "$1 wants a value (see the header of Make/evaluate.sh)"
  case "$1" in
    --seeds) seeds="$2" ;;
    --duration) duration="$2" ;;
    --players) players="$2" ;;
    --out) out="$2" ;;
    --suite) suite="$2" ;;
    --jobs) jobs="$2" ;;
    *) fail "unknown option '$1' (see the header of Make/evaluate.sh)" ;;
  esac
  shift 2
done
for n in "$seeds" "$players" "$jobs"; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || fail "'$n' is not a whole number of at least 1"
done
[[ "$duration" =~ ^[0-9]+([.][0-9]+)?$ ]] || fail "--duration: '$duration' is not a number of seconds"

bin="$TESSERA_BUILD/bin"
for app in simmatch suitereport; do
  [ -x "$bin/$app" ] || fail "$bin/$app not built; run Make/setup.sh"
done
cd "$TESSERA_ROOT"
mkdir -p "$out"
options="--ambiguity --compare Compass,NoCompass --seed 1 --matches $seeds --duration $duration --players $players"
start=$SECONDS
# The venues and their scene files, one a line (suitereport reads and checks the suite file).
"$bin/suitereport" --suite "$suite" --list >"$out/venues.txt"
while IFS=$'\t' read -r venue scene; do
  dir="$out/$venue"
  if [ -f "$dir/options.txt" ] && [ "$(cat "$dir/options.txt")" = "$options" ] && [ -f "$dir/compare.json" ]; then
    echo "evaluate: $venue already played ($dir)"
    continue
  fi
  rm -rf "$dir"
  echo "evaluate: $venue ($scene), $((SECONDS - start)) s so far"
  "$bin/simmatch" --scene "$scene" $options --jobs "$jobs" --out "$dir" >"$out/$venue.log" 2>&1 ||
    fail "simmatch failed on $venue; see $out/$venue.log"
  echo "$options" >"$dir/options.txt" # last: marks the venue as complete
done <"$out/venues.txt"
"$bin/suitereport" --suite "$suite" --scenarios Compass,NoCompass --reports "$out" --out "$out"
echo "evaluate: $((SECONDS - start)) s in all"
