#!/usr/bin/env bash
# Builds and runs the benchmarks (not part of the tests). Extra arguments go to Google
# Benchmark, e.g. --benchmark_filter=Histogram.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$TESSERA_ROOT/Make/setup.sh" >/dev/null
cd "$TESSERA_ROOT"
"$TESSERA_BUILD/bin/bench" "$@"
