#!/usr/bin/env bash
# The main job: trains the goal keeper stage by stage, as the thesis did (Chapter 7), and
# writes a report. Installs what it needs (as root; otherwise prints the install command),
# builds, then runs every stage over DDS with local workers (coordinator and workers as
# separate processes, on the loopback-only DDS config).
#
#   ./scripts/train.sh                      the quick pipeline, into runs/quick
#   ./scripts/train.sh --preset thesis      the thesis's population sizes and generations
#   ./scripts/train.sh --out DIR            somewhere else
#   ./scripts/train.sh --retrain keeper     train that stage again (or: all)
#   ./scripts/train.sh --local-workers N    workers to start here (default: 2)
#   ./scripts/train.sh --workers-elsewhere  start none here: use the workers on the domain
#   ./scripts/train.sh --domain N           DDS domain (default 0)
#   ./scripts/train.sh --seeds N            N training runs of every stage at once (GA seeds
#                                           S..S+N-1 on the same workers); the report gives
#                                           their spread and the next stage takes the best
#                                           by training fitness
#   ./scripts/train.sh --dashboard          also serve the web view of the pipeline's folder
#                                           and domain at http://127.0.0.1:8416/ while it
#                                           trains (stopped with the pipeline)
#   ./scripts/train.sh --dashboard-listen A:P  the same on another address (see the README)
#
# CGNP_BIN_DIR=DIR uses the binaries in DIR as they are (no install, no build): the tests
# run the pipeline this way.
#
# Stages: pursuit, rotation, defending, keeper (trained with displacements and the
# goal-entry penalty), keeper_thesis_conditions (as the thesis trained it). Each stage's
# best network feeds the keeper stages. A stage already finished is not trained again; an
# interrupted one resumes from its checkpoint.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

preset=quick
out=""
retrain=""
local_workers=2
domain=0
seeds=1
dashboard=""
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) preset=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --retrain) retrain=$2; shift 2 ;;
    --local-workers) local_workers=$2; shift 2 ;;
    --workers-elsewhere) local_workers=0; shift ;;
    --domain) domain=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --dashboard) dashboard=127.0.0.1:8416; shift ;;
    --dashboard-listen) dashboard=$2; shift 2 ;;
    -h|--help) sed -n '2,29p' "$0"; exit 0 ;;
    *) echo "train.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${out:-$CGNP_ROOT/runs/$preset}
stages="pursuit rotation defending keeper keeper_thesis_conditions"
case " $stages all " in *" ${retrain:-all} "*) ;; *) echo "train.sh: --retrain: no stage '$retrain' (stages: $stages, all)" >&2; exit 2 ;; esac

bin=$(cgnp_binaries)
coordinator="$bin/cgnp-coordinator"
mkdir -p "$out"
out=$(cd "$out" && pwd)
export CGNP_STAGES="$out"   # the keeper templates load the trained stages from here

# The dashboard beside the training, on the same folder and domain, stopped with the script.
if [ -n "$dashboard" ]; then
  "$coordinator" dashboard --runs "$out" --domain "$domain" --listen "$dashboard" &
  dashboard_pid=$!
  trap 'kill "$dashboard_pid" 2>/dev/null || true' EXIT
fi

started=$(date +%s)
for stage in $stages; do
  dir="$out/$stage"
  config="$CGNP_ROOT/configs/stages/$stage.textproto"
  if [ "$retrain" = all ] || [ "$retrain" = "$stage" ]; then rm -rf "$dir"; fi
  # summary.json's writer keeps this layout (coordinator/run_outputs/summary.h; SummaryTest).
  if [ -f "$dir/summary.json" ] && grep -q '"status": "done"' "$dir/summary.json"; then
    echo "== $stage: already trained ($dir; --retrain $stage to train it again)"
  else
    mode=()
    if [ -f "$dir/checkpoint.pb" ] || [ -f "$dir/seeds.json" ]; then mode=(--resume); echo "== $stage: resuming in $dir"
    else mode=(--force); echo "== $stage: training ($preset) into $dir"; fi
    "$coordinator" train --config "$config" --preset "$preset" --out "$dir" --domain "$domain" \
      --local-workers "$local_workers" --worker-binary "$bin/cgnp-worker" --seeds "$seeds" "${mode[@]}"
  fi
  "$coordinator" report --stage-dir "$dir" --stage "$stage" --config "$config" --preset "$preset"
done
"$coordinator" report --pipeline-dir "$out"
echo "== done in $(( $(date +%s) - started )) s: $out/report.md"
