#!/usr/bin/env bash
# What the compass costs on the robot's budget, in instructions a frame: for every shipped
# venue (Scenes/*.json) a short log at 640 x 480 (simrecord, as the robot Default, Oracle
# scenario, 45 frames of robot 2:3 walking and sweeping its head, as the regression logs
# are made), replayed under callgrind with one profile dump a cycle, so that each frame's
# inclusive cost of TileProjector, HistogramProvider and BackgroundMatcher::update() is
# counted on its own. Prints mean, min and max over the frames after the first 15 (the
# replay starts from an empty model; by then the tiles in view are learned, as during a
# match) and their number.
#
#   Util/compassInstructions.sh [BIN [SCENE...]]   BIN: the apps' folder (default Build/Release/bin);
#                                                  SCENE: only these venues (default Scenes/*.json but Suite.json)
#
# callgrind runs the host (x86-64) build: this kernel cannot execute 32-bit binaries, so
# valgrind's x86 tool cannot run the NAO V4 build (which qemu-i386 runs for Make/verify-nao.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$(cd "${1:-$root/Build/Release/bin}" && pwd)"
shift || true
scenes=("$@")
command -v valgrind >/dev/null || { echo "compassInstructions: valgrind is not installed" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$root"
# Every scene, not the venue suite (Scenes/Suite.json lists scenes, it is none itself).
[ ${#scenes[@]} -gt 0 ] || mapfile -t scenes < <(ls Scenes/*.json | grep -v '/Suite\.json$')
modules="TileProjector HistogramProvider BackgroundMatcher"
printf '%-13s %-26s %-26s %-26s %-26s %s\n' venue $modules together frames
for scene in "${scenes[@]}"; do
  venue="$(basename "$scene" .json)"
  "$bin/simrecord" "$scene" --player 2:3 --frames 45 --walk 0.25 0 0.5 --out "$work/$venue.log" \
    --robot Default --scenario Oracle >/dev/null
  valgrind --tool=callgrind --dump-after='tessera::Cycle::run*' --callgrind-out-file="$work/$venue.cg" \
    "$bin/replay" "$work/$venue.log" --scenario Replay >/dev/null 2>&1
  # One line a frame: the three modules' inclusive instructions.
  for dump in $(ls "$work/$venue.cg".* | sort -t. -k3 -n); do
    callgrind_annotate --inclusive=yes --threshold=100 "$dump" 2>/dev/null |
      awk -v modules="$modules" '
        BEGIN { n = split(modules, names, " ") }
        { for(i = 1; i <= n; ++i) if(index($0, "tessera::" names[i] "::update() ")) { gsub(",", "", $1); cost[i] = $1 } }
        END { for(i = 1; i <= n; ++i) printf "%d ", cost[i] + 0; print "" }'
  done >"$work/$venue.frames"
  # Skip the first 15 frames; mean [min-max] in thousands of instructions.
  awk -v venue="$venue" '
    NR > 15 {
      ++frames
      total = 0
      for(i = 1; i <= 3; ++i) { v[i] = $i; total += $i }
      v[4] = total
      for(i = 1; i <= 4; ++i) {
        sum[i] += v[i]
        if(frames == 1 || v[i] < lo[i]) lo[i] = v[i]
        if(frames == 1 || v[i] > hi[i]) hi[i] = v[i]
      }
    }
    END {
      printf "%-13s", venue
      for(i = 1; i <= 4; ++i) printf " %-26s", sprintf("%.0f k [%.0f-%.0f]", sum[i] / frames / 1e3, lo[i] / 1e3, hi[i] / 1e3)
      printf " %d\n", frames
    }' "$work/$venue.frames"
done
