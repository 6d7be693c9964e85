#!/usr/bin/env bash
# The JPEG round trip's miss (README, "Camera images from real robots"): for 3 venues x 3 seeds,
# 200 rendered pictures as the simulator delivers them (direct), as JPEG at quality 90 and 100
# imported, the direct frames with their chroma averaged over 2 x 2 pixels (c420) and the direct
# frames in 4 folds instead of 5 (folds4), each judged by compasseval --log; then the verdicts
# compared image by image (verdicts.py) and the pixels' bin changes counted (binChanges).
#   Util/jpegStudy/study.sh [OUT]     (default /tmp/jpegStudy; about 1.5 GB of logs)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-/tmp/jpegStudy}"
bin="$root/Build/Release/bin"
lib="$root/Build/Release"
mkdir -p "$out"
for tool in binChanges chroma420; do
  g++ -std=c++20 -O2 -I "$root/Src" -I /usr/include/eigen3 "$root/Util/jpegStudy/$tool.cpp" -o "$out/$tool" \
    "$lib/libTesseraPlatformLog.a" "$lib/libTesseraRepresentations.a" "$lib/libTesseraLibs.a" \
    "$lib/libTesseraFramework.a" -lzstd
done
cd "$root"
for venue in Lab2012 Hall2024 Workshop2012; do
  for seed in 1 2 3; do
    d="$out/$venue-$seed"
    "$bin/simshot" "Scenes/$venue.json" --images "$d/q90" --poses 200 --seed "$seed" --format jpg --jpeg-quality 90 \
      --log "$d/direct.log" >/dev/null
    "$bin/simshot" "Scenes/$venue.json" --images "$d/q100" --poses 200 --seed "$seed" --format jpg --jpeg-quality 100 >/dev/null
    for q in q90 q100; do
      "$bin/logimport" "$d/$q/images.csv" --out "$d/$q.log" --location "$venue" >/dev/null
      rm -rf "${d:?}/$q"
    done
    "$out/chroma420" "$d/direct.log" "$d/c420.log"
    for k in direct q90 q100 c420; do "$bin/compasseval" --log "$d/$k.log" --out "$d/$k.json" >/dev/null; done
    "$bin/compasseval" --log "$d/direct.log" --folds 4 --out "$d/folds4.json" >/dev/null
    for k in q90 q100 c420; do echo "$venue seed $seed $k: $("$out/binChanges" "$d/direct.log" "$d/$k.log")"; done
  done
done
python3 "$root/Util/jpegStudy/verdicts.py" "$out"
