#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (issue 20): configures
# Build/Asan with -DTESSERA_SANITIZE=address,undefined (Make/cmake/Sanitizers.cmake), builds the
# libraries, apps and tests (no benchmarks) and runs every CTest test in it. Any report fails
# the test it happens in: UBSan stops at its first finding, ASan at its first error, and
# LeakSanitizer fails a program that leaks at exit. Make/sanitizers/lsan.supp names the few
# leaks of third-party libraries (Mesa's llvmpipe), each explained there. Run after
# Make/setup.sh (packages, assets). Extra arguments go to ctest.
#   Make/sanitize.sh [CTEST-ARGS...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
build="${TESSERA_ASAN_BUILD:-$TESSERA_ROOT/Build/Asan}"
# -O1 with line tables: readable reports at a third of -O3's compile time.
cmake -S "$TESSERA_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=Asan -DCMAKE_CXX_FLAGS_ASAN="-O1 -g1" \
  -DCMAKE_C_FLAGS_ASAN="-O1 -g1" -DTESSERA_SANITIZE=address,undefined -DTESSERA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$TESSERA_JOBS"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$TESSERA_ROOT/Make/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j "$TESSERA_JOBS" "$@"
