#!/usr/bin/env bash
# Cross-builds the robot code for a NAO: Make/build-nao.sh v4|v6 [cmake --build args]
#   v4: NAO V4/V5 (Atom Z530, 32-bit, -march=atom), into Build/nao-v4
#   v6: NAO V6 (Atom E3845, x86-64, -march=silvermont), into Build/nao-v6
# Both link statically; neither needs ODE, OSMesa or OpenCV.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
version="${1:-}"
case "$version" in
  v4) apt_install g++-i686-linux-gnu libeigen3-dev nlohmann-json3-dev cmake ;;
  v6) apt_install g++ libeigen3-dev nlohmann-json3-dev cmake ;;
  *) echo "usage: Make/build-nao.sh v4|v6" >&2; exit 2 ;;
esac
shift
build="$TESSERA_ROOT/Build/nao-$version"
cmake -S "$TESSERA_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$TESSERA_ROOT/Make/toolchains/nao-$version.cmake" \
  -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$TESSERA_JOBS" "$@"
echo "build-nao: $version binaries in $build/bin"
