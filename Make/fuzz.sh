#!/usr/bin/env bash
# Fuzzes the log reader with libFuzzer (clang, from Debian) for a bounded time:
#   Make/fuzz.sh [SECONDS]    (default 60)
# Crashes and their inputs land in Build/Fuzz/; the corpus is kept there between runs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
seconds="${1:-60}"
apt_install clang libclang-rt-14-dev libeigen3-dev nlohmann-json3-dev libzstd-dev

out="$TESSERA_ROOT/Build/Fuzz"
mkdir -p "$out/corpus"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -I"$TESSERA_ROOT/Src" \
  "$TESSERA_ROOT/Tests/Fuzz/LogReaderFuzzer.cpp" "$TESSERA_ROOT/Src/Platform/Log/LogFile.cpp" \
  "$TESSERA_ROOT/Src/Platform/Log/MessagePackScan.cpp" "$TESSERA_ROOT/Src/Platform/Log/ImageCompression.cpp" \
  "$TESSERA_ROOT/Src/Libs/Mcap/Crc32.cpp" -DTESSERA_LOG_COMPRESSION -lzstd -o "$out/logReaderFuzzer"
[ -e "$out/corpus/seed.log" ] || TESSERA_FUZZ_SEED="$out/corpus/seed.log" "$out/logReaderFuzzer" -runs=0 "$out/corpus" >/dev/null 2>&1
cd "$out"
./logReaderFuzzer -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 corpus
