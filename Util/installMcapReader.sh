#!/usr/bin/env bash
# Installs the independent MCAP reader the tests check Tessera's MCAP files with: the npm
# packages @mcap/core and @foxglove/schemas at the versions of Tests/Apps/Mcap/package-lock.json,
# into Build/NodeModules/mcap (npm ci: exactly the locked versions, from the npm registry).
# Idempotent: does nothing when that folder already holds the locked versions. Needs node and
# npm (Make/packages.txt lists nodejs; Util/fetchBackdrops.sh installs npm where it is missing);
# without npm it only warns, and CTest skips the round trip.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SOURCE="$ROOT/Tests/Apps/Mcap"
TARGET="$ROOT/Build/NodeModules/mcap"

fail() { echo "installMcapReader: $*" >&2; exit 1; }

if [ -d "$TARGET/node_modules/@mcap/core" ] && cmp -s "$SOURCE/package-lock.json" "$TARGET/package-lock.json"; then
  exit 0
fi
if ! command -v npm >/dev/null; then
  # Not fatal: without the reader CTest skips Apps.McapRoundTrip and says why.
  echo "installMcapReader: npm not found, the MCAP reader is not installed (Debian: apt-get install npm, then re-run)" >&2
  exit 0
fi
mkdir -p "$TARGET"
cp "$SOURCE/package.json" "$SOURCE/package-lock.json" "$TARGET/"
echo "installMcapReader: installing @mcap/core and @foxglove/schemas into ${TARGET#$ROOT/}"
(cd "$TARGET" && npm ci --silent --no-audit --no-fund >/dev/null) ||
  fail "npm ci in $TARGET failed (is the npm registry reachable?)"
