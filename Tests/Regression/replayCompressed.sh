#!/usr/bin/env bash
# A regression log cut into the current log format (its images compressed), then replayed
# against the same expectations: the compression must change no pixel.
#   replayCompressed.sh LOGTOOL REPLAY LOG EXPECTED OUT
set -euo pipefail
logtool="$1" replay="$2" log="$3" expected="$4" out="$5"
mkdir -p "$(dirname "$out")"
"$logtool" cut "$log" "$out" 0 1000000000
echo "$(stat -c %s "$log") bytes as version 1, $(stat -c %s "$out") bytes compressed"
"$replay" "$out" --scenario Replay --expect "$expected"
