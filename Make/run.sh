#!/usr/bin/env bash
# The main job: set-up if needed, then a short headless simulated match of Scenes/Lab2012.json
# (3 simulated minutes, 2 robots a team, falls and penalties on) refereed by the simulator;
# prints the summary table and where the report (report.md, report.json, plots) is.
# Arguments go on to simmatch and win over these defaults, e.g.
#   Make/run.sh --compare Compass,NoCompass --matches 4
#   Make/run.sh --scene Scenes/Workshop2012.json --players 4 --duration 600  (see --help)
# The report goes to Build/Release/Reports/<scene file's name> unless --out says otherwise.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh" >/dev/null
cd "$TESSERA_ROOT"
scene=Scenes/Lab2012.json
out=""
args=("$@")
for ((i = 0; i + 1 < ${#args[@]}; i++)); do
  case "${args[i]}" in
    --scene) scene="${args[i + 1]}" ;;
    --out) out="${args[i + 1]}" ;;
  esac
done
# simmatch takes the last of an option given twice, so the user's own --scene wins.
defaults=(--scene Scenes/Lab2012.json --duration 180 --players 2)
[ -n "$out" ] || defaults+=(--out "$TESSERA_BUILD/Reports/$(basename "$scene" .json)")
exec "$TESSERA_BUILD/bin/simmatch" "${defaults[@]}" "$@"
