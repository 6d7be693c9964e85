#!/usr/bin/env bash
# Installs the npm packages of the match viewer into DIR (default Build/Vendor):
#   uplot            the plotting library built into report.html (Make/cmake/ViewerAssets.cmake)
#   playwright-core  drives Debian's chromium in the viewer's browser test (no browser download)
# Idempotent: does nothing when both are there at these versions. Nothing fetched here is committed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DIR="${1:-$ROOT/Build/Vendor}"
PACKAGES=(uplot@1.6.32 playwright-core@1.66.0)

installed() { # name@version
  local file="$DIR/node_modules/${1%@*}/package.json"
  [ -f "$file" ] && grep -q "\"version\": *\"${1##*@}\"" "$file"
}

missing=()
for package in "${PACKAGES[@]}"; do
  installed "$package" || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if ! command -v npm >/dev/null; then
  source "$ROOT/Make/common.sh" # Debian's npm apart from nodejs: see Make/packages.txt
  apt_install npm
fi
echo "fetchViewerPackages: installing ${missing[*]} into $DIR"
mkdir -p "$DIR"
# Both in a package.json of DIR: npm removes what an install in DIR does not list.
{
  echo '{"private": true, "dependencies": {'
  for package in "${PACKAGES[@]}"; do
    echo "  \"${package%@*}\": \"${package##*@}\"$([ "$package" != "${PACKAGES[-1]}" ] && echo ,)"
  done
  echo '}}'
} >"$DIR/package.json"
npm install --silent --no-audit --no-fund --prefix "$DIR" >"$DIR/npm.log" 2>&1 || {
  echo "fetchViewerPackages: npm install ${missing[*]} failed (is the npm registry reachable?):" >&2
  tail -n 5 "$DIR/npm.log" >&2
  exit 1
}
