#!/usr/bin/env bash
# The match viewer in a real browser (CTest's Viewer.Browser): a 20 s simmatch run (one robot a
# team at 320 x 240) writes report.html, then browserTest.cjs opens it in headless Chromium.
# usage: browserTest.sh SIMMATCH OUT_DIR NODE_MODULES_DIR   (from the repository root)
# Exits 77, which CTest counts as skipped, only where there is no Chromium.
set -euo pipefail
simmatch="$1" out="$2" modules="$3"
chromium="${TESSERA_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "SKIP: no Chromium at $chromium; Make/setup.sh installs Debian's chromium (Make/packages.txt)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
"$simmatch" --scene Scenes/Lab2012.json --duration 20 --players 1 --robot Regression --jobs 1 --out "$out" \
  >"$out/simmatch.log" 2>&1 || { cat "$out/simmatch.log"; exit 1; }
TESSERA_CHROMIUM="$chromium" exec node "$(dirname "${BASH_SOURCE[0]}")/browserTest.cjs" "$out/report.html" \
  "$out/screenshot.png" "$modules"
