#!/usr/bin/env bash
# Installs what Tessera needs on a Debian 12 machine, fetches the backdrop photos,
# then configures and builds into Build/Release. Safe to re-run: a warm re-run only
# checks the packages and lets CMake rebuild what changed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mapfile -t packages < <(grep -v '^\s*#' "$TESSERA_ROOT/Make/packages.txt" | grep -v '^\s*$')
apt_install "${packages[@]}"

if [ -x "$TESSERA_ROOT/Util/fetchBackdrops.sh" ]; then
  "$TESSERA_ROOT/Util/fetchBackdrops.sh"
fi
# The independent MCAP reader of the tests (npm; after fetchBackdrops.sh, which installs npm if missing).
"$TESSERA_ROOT/Util/installMcapReader.sh"
# report.html's plotting library and the browser test's driver (npm, into Build/Vendor).
"$TESSERA_ROOT/Util/fetchViewerPackages.sh"

cmake -S "$TESSERA_ROOT" -B "$TESSERA_BUILD" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$TESSERA_BUILD" -j "$TESSERA_JOBS"
