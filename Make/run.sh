#!/usr/bin/env bash
# The main job: set-up if needed, then the default module graph of the robot's cycle.
# (Once the simulator lands, this becomes a headless simulated match with its report.)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh" >/dev/null
cd "$TESSERA_ROOT"
"$TESSERA_BUILD/bin/tessera-graph" --dot "$TESSERA_BUILD/moduleGraph.dot" "$@"
