#!/usr/bin/env bash
# The test command: set-up (packages, assets, build), then every GoogleTest suite via CTest.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh"
cd "$TESSERA_BUILD"
ctest --output-on-failure -j "$TESSERA_JOBS" "$@"
