#!/usr/bin/env bash
# The main job: set-up if needed, then a short headless simulated match of Scenes/Lab2012.json
# (3 simulated minutes, 2 robots a team, falls and penalties on) refereed by the simulator;
# prints the summary table and where the report (report.md, report.json, plots) is.
# Arguments go on to simmatch, e.g.  Make/run.sh --compare Compass,NoCompass --matches 4
# or  Make/run.sh --scene Scenes/Workshop2012.json --players 4 --duration 600  (see --help).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh" >/dev/null
cd "$TESSERA_ROOT"
exec "$TESSERA_BUILD/bin/simmatch" --scene Scenes/Lab2012.json --duration 180 --players 2 \
  --out "$TESSERA_BUILD/Reports/Lab2012" "$@"
