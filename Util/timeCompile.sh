#!/usr/bin/env bash
# A compiler launcher that logs how long each compile or link takes, to see where a build's
# time goes (GCC has no -ftime-trace):
#   TESSERA_COMPILE_TIMES=/tmp/times.tsv cmake -S . -B Build/Timed \
#     -DCMAKE_CXX_COMPILER_LAUNCHER=$PWD/Util/timeCompile.sh
#   cmake --build Build/Timed -j2; sort -rn /tmp/times.tsv | head -20
# Each line: wall seconds, user+system CPU seconds, the output file (-o). Not ccache, so the
# precompiled headers stay on.
log="${TESSERA_COMPILE_TIMES:-/tmp/tessera-compile-times.tsv}"
output=""
previous=""
for arg in "$@"; do
  [ "$previous" = "-o" ] && output="$arg"
  previous="$arg"
done
TIMEFORMAT="%R	%U	%S"
{ time "$@" 2>&3; } 3>&2 2>"$log.$$" || { status=$?; rm -f "$log.$$"; exit "$status"; }
read -r wall user system <"$log.$$"
rm -f "$log.$$"
awk -v w="$wall" -v u="$user" -v s="$system" -v o="$output" 'BEGIN { printf "%s\t%.3f\t%s\n", w, u + s, o }' >>"$log"
