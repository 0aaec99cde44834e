#!/usr/bin/env bash
# Builds the project (build/) and runs the simulation benchmark, cgnp-sim-bench: the four
# scenarios' full evaluations against bare Box2D stepping of the same worlds, then a table
# of the overhead and the Goal Defending evaluations per second (worker/bench/).
#   ./scripts/bench.sh                                 every benchmark, 0.5 s each (< 1 min)
#   ./scripts/bench.sh --benchmark_filter=GoalDefending
#   ./scripts/bench.sh --benchmark_repetitions=3       steadier numbers, three times as long
# Every argument goes to cgnp-sim-bench (Google Benchmark's --benchmark_* flags).
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

cgnp_ensure_packages
cgnp_build "$CGNP_ROOT/build"
exec "$CGNP_ROOT/build/bin/cgnp-sim-bench" "$@"
