#!/usr/bin/env bash
# The compass on rendered frames of every venue of the suite (compasseval, no match), twice: with
# the location's virtual wall (backgroundWallProvider.json: for most venues where the backdrop
# stands) and with the wall a team sets up without measuring the venue
# (Config/Walls/teamRectangle.json: a rectangle 1 m beyond the carpet). Prints one table, venue x
# wall: frames judged, peak within 10 and 20 deg, mirror image rejected (the belief right), each
# share with its standard error over the frames, and the ring's learned tiles.
#
#   Util/compassSuite.sh [--poses N] [--suite FILE] [--team-wall FILE] [--out DIR] [--bin DIR]
#   --poses      random poses a run (default 200: about 2-4 s a run, 2 runs a venue)
#   --suite      default Scenes/Suite.json
#   --team-wall  default Config/Walls/teamRectangle.json
#   --out        default Build/Release/Reports/CompassSuite: DIR/<venue>/{location,team}.json
#                (compasseval --out), DIR/table.md and DIR/table.json
#   --bin        the apps' folder (default Build/Release/bin)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
poses=200 suite="$root/Scenes/Suite.json" teamWall="$root/Config/Walls/teamRectangle.json"
out="$root/Build/Release/Reports/CompassSuite" bin="$root/Build/Release/bin"
fail() { echo "compassSuite: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || fail "$1 wants a value (see the header of Util/compassSuite.sh)"
  case "$1" in
    --poses) poses="$2" ;;
    --suite) suite="$2" ;;
    --team-wall) teamWall="$2" ;;
    --out) out="$2" ;;
    --bin) bin="$2" ;;
    *) fail "unknown option '$1' (see the header of Util/compassSuite.sh)" ;;
  esac
  shift 2
done
[[ "$poses" =~ ^[1-9][0-9]*$ ]] || fail "--poses: '$poses' is not a whole number of at least 1"
[ -f "$teamWall" ] || fail "--team-wall: no file $teamWall"
command -v jq >/dev/null || fail "jq is not installed; run Make/setup.sh"
for app in compasseval suitereport; do
  [ -x "$bin/$app" ] || fail "$bin/$app not built; run Make/setup.sh"
done
# Paths given relative to where the script was called from, before it moves to the root.
suite="$(realpath "$suite")" teamWall="$(realpath "$teamWall")"
mkdir -p "$out"
out="$(realpath "$out")"
cd "$root"

"$bin/suitereport" --suite "$suite" --list >"$out/venues.txt"
while IFS=$'\t' read -r venue scene; do
  mkdir -p "$out/$venue"
  echo "compassSuite: $venue" >&2
  "$bin/compasseval" --scene "$scene" --poses "$poses" --out "$out/$venue/location.json" >"$out/$venue/location.txt" ||
    fail "compasseval failed on $venue; see $out/$venue/location.txt"
  "$bin/compasseval" --scene "$scene" --poses "$poses" --wall "$teamWall" --out "$out/$venue/team.json" \
    >"$out/$venue/team.txt" || fail "compasseval failed on $venue with the team's wall; see $out/$venue/team.txt"
done <"$out/venues.txt"

# One row a venue and wall, in the suite's order; shares as fractions, their standard errors
# sqrt(p (1 - p) / frames).
while IFS=$'\t' read -r venue scene; do
  for wall in location team; do
    jq --arg venue "$venue" --arg wall "$wall" '
      def se(p): if .frames > 0 then (p * (1 - p) / .frames) | sqrt else 0 end;
      {venue: $venue, wall: $wall, poses, frames, learnedTiles, ringTiles,
       withinTen: .truth.withinTen, withinTenSe: se(.truth.withinTen),
       withinTwenty: .truth.withinTwenty, withinTwentySe: se(.truth.withinTwenty),
       mirrorRejected: .truth.mirrorRejected, mirrorRejectedSe: se(.truth.mirrorRejected)}' \
      "$out/$venue/$wall.json"
  done
done <"$out/venues.txt" | jq -s . >"$out/table.json"

jq -r '
  def d1(x): (x * 1000 | round) as $t | "\(($t - $t % 10) / 10).\($t % 10)";
  def pct(p; s): "\(d1(p)) ± \(d1(s)) %";
  "| venue | wall | frames | within 10 deg | within 20 deg | mirror rejected | learned tiles |",
  "| --- | --- | --: | --: | --: | --: | --: |",
  (.[] | "| \(.venue) | \(.wall) | \(.frames) of \(.poses) | \(pct(.withinTen; .withinTenSe)) | " +
         "\(pct(.withinTwenty; .withinTwentySe)) | \(pct(.mirrorRejected; .mirrorRejectedSe)) | " +
         "\(.learnedTiles) of \(.ringTiles) |")' "$out/table.json" | tee "$out/table.md"
