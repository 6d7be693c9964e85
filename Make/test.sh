#!/usr/bin/env bash
# The test command: set-up (packages, assets, build), the NAO V4 cross-build checked under
# qemu-i386 against the host build's regression expectations, then every GoogleTest suite
# and regression replay via CTest. Extra arguments go to ctest.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh"
"$TESSERA_ROOT/Make/verify-nao.sh"
cd "$TESSERA_BUILD"
ctest --output-on-failure -j "$TESSERA_JOBS" "$@"
