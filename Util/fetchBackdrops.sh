#!/usr/bin/env bash
# Fetches the simulator's backdrop photographs and converts them to PNG in Assets/Backdrops/.
# Source: the CC0 equirectangular panoramas in the npm package @pmndrs/assets
# (hdri/<name>.exr.js: a JS module exporting a base64 data URL of an OpenEXR file).
# Debian's OpenCV 4.6 reads these EXR files (DWAB-compressed) through OpenEXR 3.1, so the
# converter (Util/exrToPng.cpp) needs nothing else. Debian's blender-data is not used: its
# 1024x512 studio-light worlds are generic outdoor and studio scenes for ~100 MB installed,
# while @pmndrs/assets has the indoor halls an SPL field stands in (512x256, 1.4 px/deg).
# Idempotent: does nothing when every PNG is already there. Needs npm, g++ and OpenCV's
# imgcodecs (Make/packages.txt lists them). Nothing fetched here is committed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$ROOT/Assets/Backdrops"
PACKAGE="@pmndrs/assets@1.7.0"
# The venues of Scenes/Suite.json: indoor halls, and as outdoor stress cases (bright sky above,
# no walls, far-away background) city, venice, bridge and park.
NAMES=(lab workshop hall warehouse lobby apartment studio city venice bridge park)

fail() { echo "fetchBackdrops: $*" >&2; exit 1; }

missing=()
for name in "${NAMES[@]}"; do
  [ -s "$OUT/$name.png" ] || missing+=("$name")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if ! command -v npm >/dev/null; then
  # Debian ships npm apart from nodejs; install it here rather than in packages.txt (see there).
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "fetchBackdrops: installing npm"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq npm >/dev/null ||
    fail "npm not found and 'apt-get install npm' failed; install npm and re-run Make/setup.sh"
fi
command -v g++ >/dev/null || fail "g++ not found; install build-essential (Make/setup.sh does)"
[ -f /usr/include/opencv4/opencv2/imgcodecs.hpp ] ||
  fail "OpenCV headers not found; install libopencv-imgcodecs-dev (Make/setup.sh does)"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The converter is tiny; build it here because this runs before CMake configures the project.
g++ -O2 -std=c++17 -I/usr/include/opencv4 "$ROOT/Util/exrToPng.cpp" -o "$work/exrToPng" \
  -lopencv_imgcodecs -lopencv_core || fail "cannot build Util/exrToPng.cpp"

echo "fetchBackdrops: fetching $PACKAGE for ${missing[*]}"
(cd "$work" && npm pack --silent "$PACKAGE" >/dev/null 2>"$work/npm.log") ||
  fail "npm pack $PACKAGE failed (is the npm registry reachable?): $(tail -n 3 "$work/npm.log")"
tarball="$(ls "$work"/pmndrs-assets-*.tgz 2>/dev/null | head -n 1)"
[ -n "$tarball" ] || fail "npm pack produced no tarball"

mkdir -p "$OUT"
for name in "${missing[@]}"; do
  tar -xzf "$tarball" -C "$work" "package/hdri/$name.exr.js" 2>/dev/null ||
    fail "$PACKAGE has no hdri/$name.exr.js"
  # Strip "export default 'data:application/exr;base64," and the closing quote.
  sed -e "s/^export default '[^,]*,//" -e "s/'[[:space:];]*$//" "$work/package/hdri/$name.exr.js" |
    tr -d '\n' | base64 -d >"$work/$name.exr" || fail "cannot decode hdri/$name.exr.js"
  "$work/exrToPng" "$work/$name.exr" "$work/$name.png" || fail "cannot convert $name.exr"
  # Assets is shared by every worktree: copy beside the target, then rename (atomic on one file
  # system), so that nobody reads a half-written photo.
  cp "$work/$name.png" "$OUT/.$name.png.$$"
  mv "$OUT/.$name.png.$$" "$OUT/$name.png"
  echo "fetchBackdrops: wrote Assets/Backdrops/$name.png"
done
