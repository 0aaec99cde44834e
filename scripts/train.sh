#!/usr/bin/env bash
# The main job: trains the goal keeper. Installs what it needs (as root; otherwise prints the
# install command), builds, and runs.
#
# Until the coordinator lands (issue 4) this builds everything and shows the networks the
# pipeline starts from: the thesis's four networks, imported, with their solution spaces.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

cgnp_ensure_packages
cgnp_build "$CGNP_ROOT/build"
worker="$CGNP_ROOT/build/bin/cgnp-worker"

echo "Built $worker."
echo "The training pipeline (coordinator + workers over DDS) is not built yet; it will run:"
echo "  pursuit -> rotation -> defending -> keeper, each stage training on the one before."
for f in "$CGNP_ROOT"/configs/thesis/appendix_*.xml; do
  echo "  $(basename "$f"):" $("$worker" describe --network "$f" |
    grep -E '^  "(node_count|gene_count|solution_space)"' | tr -d '",')
done
