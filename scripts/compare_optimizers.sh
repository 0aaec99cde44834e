#!/usr/bin/env bash
# The optimizer comparison of docs/RESULTS.md: each optimizer on a stage with the same
# budget (the preset's population x generations and hill-climbing rounds), N GA seeds each,
# in this process's threads (no DDS), judged on the validation seed: never the held-out one,
# which only judges the choice afterwards.
#
#   ./scripts/compare_optimizers.sh                       pursuit, rotation, defending; 5 seeds
#   ./scripts/compare_optimizers.sh --stages "keeper" --stages-dir runs/quick
#   options: --stages "S ..." --optimizers "O ..." --seeds N --preset P --out DIR
#            --validation-seed V (default 2000001) --stages-dir DIR (the trained stages the
#            keeper templates load; default runs/quick)
#
# Prints, per stage and optimizer, the mean ± sd of the validation figure over seeds and the
# paired comparisons, as each stage report's "Across N training seeds" section gives them.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

stages="pursuit rotation defending"
optimizers="simple_ga adaptive_ga tournament_mu_plus_lambda"
seeds=5
preset=quick
out=$CGNP_ROOT/runs/optimizers
validation_seed=2000001
stages_dir=$CGNP_ROOT/runs/quick
while [ $# -gt 0 ]; do
  case "$1" in
    --stages) stages=$2; shift 2 ;;
    --optimizers) optimizers=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --preset) preset=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --validation-seed) validation_seed=$2; shift 2 ;;
    --stages-dir) stages_dir=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "compare_optimizers.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

bin=$(cgnp_binaries)
export CGNP_STAGES=$stages_dir
mkdir -p "$out"
for stage in $stages; do
  config="$CGNP_ROOT/configs/stages/$stage.textproto"
  for optimizer in $optimizers; do
    dir="$out/$stage/$optimizer"
    mkdir -p "$out/$stage"
    if [ ! -f "$dir/seeds.json" ] || ! grep -q '"chosen_seed"' "$dir/seeds.json"; then
      "$bin/cgnp-coordinator" train --config "$config" --preset "$preset" --optimizer "$optimizer" \
        --seeds "$seeds" --in-process --out "$dir" --force > "$dir.log" 2>&1 \
        || { echo "compare_optimizers.sh: $stage/$optimizer failed; see $dir.log" >&2; exit 3; }
    fi
    "$bin/cgnp-coordinator" report --stage-dir "$dir" --stage "$stage" --heldout-seed "$validation_seed" >/dev/null
    echo "== $stage, $optimizer ($seeds seeds, preset $preset, validation seed $validation_seed)"
    sed -n '/^## Across/,/^sd is/p' "$dir/report.md" | grep -E '^\| (mean ± sd|best|final − )' || true
  done
done
