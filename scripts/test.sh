#!/usr/bin/env bash
# Builds the project and runs every test through ctest.
#   ./scripts/test.sh              build in build/, run the tests
#   ./scripts/test.sh --sanitize   build with ASan + UBSan in build-sanitize/, run the same tests
# Extra arguments after the options go to ctest (e.g. -R Genome).
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

build_dir="$CGNP_ROOT/build"
cmake_args=()
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build_dir="$CGNP_ROOT/build-sanitize"
  cmake_args+=(-DCGNP_SANITIZE=ON)
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$CGNP_ROOT/tests/sanitizer/lsan.supp:print_suppressions=0}
  # Benchmarks' smoke runs time things; under the sanitizers they only slow the suite down.
  set -- -LE benchmark "$@"
fi

cgnp_ensure_packages
cgnp_build "$build_dir" "${cmake_args[@]}"
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "$@" </dev/null
