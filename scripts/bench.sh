#!/usr/bin/env bash
# Builds the project (build/, or $CGNP_BUILD_DIR) and runs its benchmarks:
#
#   ./scripts/bench.sh [FLAGS]              the simulation benchmark, cgnp-sim-bench: the four
#                                           scenarios' full evaluations against bare Box2D
#                                           stepping of the same worlds, then a table of the
#                                           overhead and the Goal Defending evaluations per
#                                           second (worker/bench/); 0.5 s each (< 1 min)
#   ./scripts/bench.sh --benchmark_filter=GoalDefending
#   ./scripts/bench.sh --benchmark_repetitions=3       steadier numbers, three times as long
#       FLAGS go to cgnp-sim-bench (Google Benchmark's --benchmark_* flags).
#
#   ./scripts/bench.sh --dispatch [FLAGS]   the dispatch benchmark, cgnp-dispatch-bench
#                                           (coordinator/bench/), about 5 minutes:
#       1. raw Cyclone DDS round trips of TaskBatch / ResultBatch samples to an echo process;
#       2. dispatch capacity: tasks/s of DdsDispatcher::EvaluateAll over 2 worker processes
#          with a no-op evaluation, at the defaults (batch_size 16, capacity 32 x threads), at
#          batch_size 1, and with workers started with --capacity N, beside the raw figures;
#       3. efficiency: Goal Defending evaluations/s and CPU per evaluation (every process)
#          on 2 local workers over DDS against in-process threads, 5 repetitions of A B B A
#          on the quiet machine and 5 beside 2 spinning processes, the ratios' spread
#          against 0.97, and a bit-for-bit check of the results (exit status 1 when they
#          differ); about 3-5 minutes.
#       FLAGS go to cgnp-dispatch-bench: --quick (tiny), --part raw|dispatch|efficiency,
#       --domain D (uses D..D+3, within 200..219; default 210), --capacity N (repeatable),
#       --tasks N, --genomes N, --shots N, --efficiency-repetitions N,
#       --competing-load N; --help lists them all. Every participant uses
#       configs/dds/loopback.xml (--dds-config): loopback only.
#
#   ./scripts/bench.sh --scale [FLAGS]      the scale model, cgnp-scale-bench (coordinator/bench/),
#                                           about 2 minutes: generation time and worker use
#                                           over DDS at 1-32 local workers whose evaluations
#                                           sleep a synthetic log-normal cost, a model fitted
#                                           on 1-16 and checked on 32, and its predictions
#                                           at 100, 1,000 and 10,000 workers with and without
#                                           shot slices. FLAGS: --workers, --fit-up-to,
#                                           --populations, --cost-ms, --cost-sigma, ...; --help.
#
#   ./scripts/bench.sh --all                all three, with their default settings.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

build=${CGNP_BUILD_DIR:-$CGNP_ROOT/build}
mode=sim
case "${1:-}" in
  --dispatch) mode=dispatch; shift ;;
  --scale) mode=scale; shift ;;
  --all) mode=all; shift ;;
esac

cgnp_ensure_packages
cgnp_build "$build"
case "$mode" in
  sim) exec "$build/bin/cgnp-sim-bench" "$@" ;;
  dispatch) exec "$build/bin/cgnp-dispatch-bench" --dds-config "$CGNP_ROOT/configs/dds/loopback.xml" "$@" ;;
  scale) exec "$build/bin/cgnp-scale-bench" --dds-config "$CGNP_ROOT/configs/dds/loopback.xml" "$@" ;;
  all)
    if [ $# -gt 0 ]; then
      echo "bench.sh: --all takes no further flags (use --dispatch FLAGS or the simulation flags alone)" >&2
      exit 2
    fi
    "$build/bin/cgnp-sim-bench"
    echo
    "$build/bin/cgnp-dispatch-bench" --dds-config "$CGNP_ROOT/configs/dds/loopback.xml"
    echo
    exec "$build/bin/cgnp-scale-bench" --dds-config "$CGNP_ROOT/configs/dds/loopback.xml" ;;
esac
