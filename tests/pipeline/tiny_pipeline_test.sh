#!/usr/bin/env bash
# The pipeline of scripts/train.sh end to end with the tiny presets, over DDS with local
# workers on a domain of its own: every stage trains, feeds the keeper stages, and leaves
# its network, CSV, summary, held-out evaluation and report; a second run trains nothing.
#   tiny_pipeline_test.sh BIN_DIR DOMAIN
set -euo pipefail
bin=$1
domain=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d /tmp/cgnp_pipeline.XXXXXX)
trap 'rm -rf "$out"' EXIT
passed=0
failed=0
check() {   # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $what"; fi
}

CGNP_BIN_DIR=$bin "$root/scripts/train.sh" --preset tiny --out "$out" --domain "$domain" > "$out/first.log" 2>&1 ||
  { cat "$out/first.log"; echo "0 passed, 1 failed"; exit 1; }
for stage in pursuit rotation defending keeper keeper_thesis_conditions; do
  for file in best.textproto generations.csv summary.json heldout.json report.md fitness.png network.dot episode.png; do
    check "$stage/$file" test -s "$out/$stage/$file"
  done
  check "$stage finished" grep -q '"status": "done"' "$out/$stage/summary.json"
  check "$stage says its preset" grep -q '"preset": "tiny"' "$out/$stage/summary.json"
done
check "keeper nests the trained pursuit network" grep -q 'TARGET_KEEPER_LINE' "$out/keeper/best.textproto"
check "keeper nests the trained rotation network" grep -q 'TARGET_NORTH' "$out/keeper/best.textproto"
for stage in keeper keeper_thesis_conditions; do
  check "$stage is set beside the hand-designed keeper that goes home" \
    grep -q '"keeper_home": {' "$out/$stage/heldout.json"
done
check "pipeline report" test -s "$out/report.md"
for stage in pursuit rotation defending keeper keeper_thesis_conditions; do
  # A judged results row for the stage (a trained stage's row links its report and is not
  # the row of a stage that did not finish).
  check "pipeline report judges $stage" grep -q "]($stage/report.md) .*| \(yes\|no\)" "$out/report.md"
done
check "no stage left untrained" bash -c "! grep -q 'not trained\|did not finish' '$out/report.md'"
check "no training-time target for the tiny preset" bash -c "! grep -q 'Whole pipeline' '$out/report.md'"

CGNP_BIN_DIR=$bin "$root/scripts/train.sh" --preset tiny --out "$out" --domain "$domain" > "$out/second.log" 2>&1
check "a second run trains nothing" test "$(grep -c 'already trained' "$out/second.log")" -eq 5

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
