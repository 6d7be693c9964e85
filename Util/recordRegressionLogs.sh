#!/usr/bin/env bash
# Makes the regression set in Tests/Regression: short simulator logs and, for each, the
# outputs the compass modules are expected to give when the log is replayed.
#
#   Util/recordRegressionLogs.sh                  record the logs anew, then the expectations
#   Util/recordRegressionLogs.sh --expectations   keep the logs, regenerate the expectations only
#
# Run the second after an intended change of a compass module; review its diff like code.
# Both use the build in Build/Release (Make/setup.sh makes it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TESSERA_BUILD:-$root/Build/Release}/bin"
logs="$root/Tests/Regression/Logs"
cd "$root"
# Recorded as the robot "Regression" (upper camera at 320 x 240, to keep the logs small) in
# the Oracle scenario (the compass on the pose from ground truth), replayed in the Replay
# scenario (the compass on the logged pose), as CTest replays them. The location is the
# scene's field; the replay finds it and the robot in the log's header.
checked="CameraMatrix,BackgroundTiles,TileHistograms,OrientationPDF"
tolerance=1e-3

# name, scene, location, player, frames, walk (vx vy omega)
regression_logs=(
  "labStanding Scenes/Lab2012.json Default 1:1 10 0 0 0"
  "hallWalking Scenes/Hall2024.json Hall2024 2:3 12 0.25 0 0.5"
)

if [ "${1:-}" != "--expectations" ]; then
  mkdir -p "$logs"
  for entry in "${regression_logs[@]}"; do
    read -r name scene location player frames vx vy omega <<<"$entry"
    "$bin/simrecord" "$scene" --player "$player" --frames "$frames" --walk "$vx" "$vy" "$omega" \
      --out "$logs/$name.log" --robot Regression --location "$location" --scenario Oracle
  done
fi
for log in "$logs"/*.log; do
  name="$(basename "$log" .log)"
  "$bin/replay" "$log" --scenario Replay --check "$checked" --tolerance "$tolerance" \
    --write-expect "$logs/$name.expected.json" >/dev/null
  echo "recordRegressionLogs: $name: expectations in Tests/Regression/Logs/$name.expected.json"
done
