#!/usr/bin/env bash
# Proves that the cross-built robot code computes what the host build computes: builds the
# NAO V4 target (32-bit, -march=atom, static) and runs it under qemu-i386 on every
# regression log in Tests/Regression/Logs, comparing with the expectations the host build
# stored there (`<name>.expected.json`, with their tolerance):
#   1. the 32-bit `replay LOG --expect EXPECTED` (the compass modules rerun on the log);
#   2. the 32-bit robot program itself, `tessera --replay LOG --expect EXPECTED`.
#   Make/verify-nao.sh [--no-build]        exit 0 when every log matches
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
apt_install qemu-user
build=1
[ "${1:-}" = "--no-build" ] && build=0
if [ "$build" = 1 ]; then
  "$TESSERA_ROOT/Make/build-nao.sh" v4 --target replay tessera >/dev/null
fi
bin="$TESSERA_ROOT/Build/nao-v4/bin"
checked="CameraMatrix,BackgroundTiles,TileHistograms,OrientationPDF"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$TESSERA_ROOT" # the apps find ./Config

shopt -s nullglob
logs=("$TESSERA_ROOT"/Tests/Regression/Logs/*.log)
[ ${#logs[@]} -gt 0 ] || { echo "verify-nao: no logs in Tests/Regression/Logs" >&2; exit 1; }
failed=0
for log in "${logs[@]}"; do
  name="$(basename "$log" .log)"
  expected="${log%.log}.expected.json"
  [ -f "$expected" ] || { echo "verify-nao: $name: no $expected" >&2; failed=1; continue; }
  for program in replay tessera; do
    replay_option=$([ "$program" = tessera ] && echo --replay || true)
    status=0
    qemu-i386 "$bin/$program" $replay_option "$log" --scenario Replay --expect "$expected" >"$work/$name.$program.txt" 2>&1 || status=$?
    # The apps' exit status: 0 the outputs match, 1 they differ, anything else the run failed.
    case "$status" in
      0) echo "verify-nao: $name: 32-bit $program: $(grep '^PASSED' "$work/$name.$program.txt")"; continue ;;
      1) echo "verify-nao: $name: 32-bit $program differs from the host build's expectations:" >&2 ;;
      *) echo "verify-nao: $name: 32-bit $program failed to run (exit status $status):" >&2 ;;
    esac
    sed 's/^/  /' "$work/$name.$program.txt" | tail -25 >&2
    failed=1
  done
done
exit "$failed"
