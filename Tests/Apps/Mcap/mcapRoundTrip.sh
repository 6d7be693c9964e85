#!/usr/bin/env bash
# CTest Apps.McapRoundTrip: writes MCAP files with `logtool mcap` (a regression log) and
# `simmatch --mcap --log` (a 3 s match of one robot a team) and reads them back with the
# independent reader (readMcap.js on @mcap/core). Exit 77 (skipped) where node or the
# reader is not installed (Util/installMcapReader.sh installs it).
#   mcapRoundTrip.sh BIN_DIR OUT_DIR     (run from the source root)
set -euo pipefail
BIN="$1"
OUT="$2"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
MODULES="$(pwd)/Build/NodeModules/mcap/node_modules"

if ! command -v node >/dev/null; then
  echo "SKIPPED: node not found (Make/packages.txt lists nodejs)"
  exit 77
fi
if [ ! -d "$MODULES/@mcap/core" ] || [ ! -d "$MODULES/@foxglove/schemas" ]; then
  echo "SKIPPED: @mcap/core is not installed in $MODULES; run Util/installMcapReader.sh (Make/setup.sh does)"
  exit 77
fi
rm -rf "$OUT"
mkdir -p "$OUT"
"$BIN/logtool" mcap Tests/Regression/Logs/hallWalking.log "$OUT/hallWalking.mcap"
"$BIN/simmatch" --duration 3 --players 1 --seed 3 --jobs 1 --threads 1 --mcap --log --out "$OUT/match" >/dev/null
export NODE_PATH="$MODULES"
node "$HERE/readMcap.js" log "$OUT/hallWalking.mcap"
node "$HERE/readMcap.js" match "$OUT/match/match-3/match.mcap" "$OUT/match/match-3/tracks.csv"
