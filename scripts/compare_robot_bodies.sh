#!/usr/bin/env bash
# The physics check of docs/BENCHMARKS.md "Simulation cost": fixed networks evaluated with the
# two-piece robot (the platform's) and the eleven-piece one it replaced, on the same seeds, with
# each figure's sampling error and the difference in standard errors (z). The two bodies
# have one outline; the two-piece one also has the outline's own inertia (10% more than the
# eleven pieces as Box2D stored them), so trajectories part after the first contact and the
# figures can agree only statistically. Both bodies meet the ball as --contact says.
#
#   ./scripts/compare_robot_bodies.sh [--seeds N] [--stages-dir DIR] [--threads T] [--contact C]
#                                     [--against BODY]
#     --seeds N       seeds 6000001..6000000+N (default 21: 21,000 shots per goal network,
#                     10,080 pursuit runs); they judge nothing else
#     --stages-dir D  trained stages (pursuit/, rotation/, defending/, keeper/ with best.textproto):
#                     adds them, and keeper_home over them; default none
#     --threads T     evaluations at once (default 2)
#     --contact C     platform.ball_contact: CONTINUOUS (the platform's, default) or DISCRETE
#                     (the platform's before it, with which the eleven pieces were used)
#     --against BODY  the body set beside TWO_PIECES: ELEVEN_PIECES (default, as Box2D gave
#                     them their mass) or ELEVEN_PIECES_OUTLINE_MASS (the outline's mass,
#                     centre and inertia, the two pieces': the cut alone differs)
#
# Prints one row per network and figure: the mean with each body, its standard error (a share
# of independent shots or runs: binomial; a never-reset keeper's save rate and a fitness: over
# the seeds), the difference and z.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

seeds=21
stages_dir=
threads=2
contact=CONTINUOUS
against=ELEVEN_PIECES
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --stages-dir) stages_dir=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --contact) contact=$2; shift 2 ;;
    --against) against=$2; shift 2 ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    *) echo "compare_robot_bodies.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$contact" in
  CONTINUOUS|DISCRETE) ;;
  *) echo "compare_robot_bodies.sh: --contact $contact: give CONTINUOUS or DISCRETE" >&2; exit 2 ;;
esac
case "$against" in
  ELEVEN_PIECES|ELEVEN_PIECES_OUTLINE_MASS) ;;
  *) echo "compare_robot_bodies.sh: --against $against: give ELEVEN_PIECES or ELEVEN_PIECES_OUTLINE_MASS" >&2; exit 2 ;;
esac

bin=$(cgnp_binaries)
configs=$CGNP_ROOT/configs
export CGNP_CONFIG_DIR=$configs
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name | network | scenario | figures (metric:kind) | platform text added to the body's
# kind: shots (a share over independent shots: binomial error), keeper (a share over the
# shots of a never-reset keeper, which are not independent: error over the seeds' shares),
# seeds (a fitness: error over the seeds), displacements (recoveries over displacements)
# Goal Defending and the keepers are measured under both outcome rules: thesis (a save at the
# first touch; the only rule when issue 15 was filed) and strict (play on after a touch).
d=$configs/scenarios
cases=(
  "pong keeper, keeper (thesis)|$configs/networks/pong_keeper.textproto|$d/goal_keeper.textproto|save_rate:keeper|"
  "pong keeper, keeper (strict)|$configs/networks/pong_keeper.textproto|$d/goal_keeper_strict.textproto|save_rate:keeper|"
  "Appendix D reduced, thesis keeper (thesis)|$configs/networks/appendix_d_reduced.textproto|$d/goal_keeper_thesis.textproto|save_rate:keeper|"
  "Appendix D reduced, thesis keeper (strict)|$configs/networks/appendix_d_reduced.textproto|$d/goal_keeper_thesis_strict.textproto|save_rate:keeper|"
  "pong keeper, defending (thesis)|$configs/networks/pong_keeper.textproto|$d/goal_defending.textproto|save_rate:shots|"
  "pong keeper, defending (strict)|$configs/networks/pong_keeper.textproto|$d/goal_defending_strict.textproto|save_rate:shots|"
  "Appendix C, defending (thesis)|$configs/networks/goal_defending.textproto|$d/goal_defending.textproto|save_rate:shots|"
  "Appendix C, defending (strict)|$configs/networks/goal_defending.textproto|$d/goal_defending_strict.textproto|save_rate:shots|"
  "Appendix A, pursuit|$configs/thesis/appendix_a_target_pursuit.xml|$d/target_pursuit.textproto|fitness:seeds|"
  "fuzzy engine, pursuit|$configs/networks/fuzzy_pursuit.textproto|$d/target_pursuit.textproto|fitness:seeds reached_share:runs|"
  "Appendix B, rotation|$configs/networks/appendix_b_rotation.textproto|$d/target_rotation.textproto|fitness:seeds|"
)
if [ -n "$stages_dir" ]; then
  export CGNP_STAGES=$stages_dir
  reach=" intercept_reach_mm: 400"  # the keeper stage's platform (configs/stages/keeper.textproto)
  cases+=(
    "trained pursuit|$stages_dir/pursuit/best.textproto|$d/target_pursuit.textproto|fitness:seeds reached_share:runs|"
    "trained rotation|$stages_dir/rotation/best.textproto|$d/target_rotation.textproto|fitness:seeds|"
    "trained defending (thesis)|$stages_dir/defending/best.textproto|$d/goal_defending.textproto|save_rate:shots|"
    "trained defending (strict)|$stages_dir/defending/best.textproto|$d/goal_defending_strict.textproto|save_rate:shots|"
    "keeper_home over the stages (thesis)|$configs/networks/keeper_home.textproto|$d/goal_keeper.textproto|save_rate:keeper recoveries:displacements|$reach"
    "keeper_home over the stages (strict)|$configs/networks/keeper_home.textproto|$d/goal_keeper_strict.textproto|save_rate:keeper recoveries:displacements|$reach"
    "trained keeper (thesis)|$stages_dir/keeper/best.textproto|$d/goal_keeper.textproto|save_rate:keeper recoveries:displacements|$reach"
    "trained keeper (strict)|$stages_dir/keeper/best.textproto|$d/goal_keeper_strict.textproto|save_rate:keeper recoveries:displacements|$reach"
  )
fi

# One line per evaluation: case index, body, seed, then the JSON.
jobs=$work/jobs
: >"$jobs"
for i in "${!cases[@]}"; do
  IFS='|' read -r _ network scenario _ platform <<<"${cases[$i]}"
  for body in TWO_PIECES "$against"; do
    for ((k = 1; k <= seeds; k++)); do
      echo "$i $body $((6000000 + k)) $network $scenario robot_body: $body ball_contact: $contact$platform" >>"$jobs"
    done
  done
done
export bin work
xargs -P "$threads" -L 1 bash -c '
  out=$("$bin/cgnp-worker" eval --network "$3" --scenario "$4" --seed "$2" --platform "${*:5}") ||
    { echo "compare_robot_bodies.sh: cgnp-worker eval failed for $3 on seed $2" >&2; exit 255; }
  echo "$0 $1 $2 $out" >"$work/result.$0.$1.$2"' <"$jobs"

# A JSON metric's value from one line of `eval` output.
metric() { grep -o "\"$1\":[-0-9.e+]*" <<<"$2" | head -1 | cut -d: -f2; }

printf '%-44s %-14s %12s %12s %12s %12s %10s %6s\n' network figure "two pieces" "se" "eleven" "se" "difference" "z"
for i in "${!cases[@]}"; do
  IFS='|' read -r name _ _ figures _ <<<"${cases[$i]}"
  for figure in $figures; do
    m=${figure%%:*} kind=${figure#*:}
    declare -A mean=() se=()
    for body in TWO_PIECES "$against"; do
      values=
      for ((k = 1; k <= seeds; k++)); do
        line=$(cat "$work/result.$i.$body.$((6000000 + k))")
        v=$(metric "$m" "$line")
        case "$kind" in
          seeds) values+="$v 1"$'\n' ;;
          keeper) values+="$v 1"$'\n' ;;
          shots) values+="$v $(metric shots "$line")"$'\n' ;;
          runs) values+="$v $(metric runs "$line")"$'\n' ;;
          displacements) values+="$(metric recoveries "$line") $(metric displacements "$line") ratio"$'\n' ;;
        esac
      done
      # seeds, keeper: mean and sd/sqrt(n) over the seeds (each seed plays the same number of
      # shots); else a pooled share p over n trials, se sqrt(p(1-p)/n) (a recovery count over
      # displacements likewise).
      read -r mean[$body] se[$body] < <(awk -v kind="$kind" '
        NF == 0 { next }
        kind == "seeds" || kind == "keeper" { s += $1; ss += $1 * $1; n++; next }
        $3 == "ratio" { hits += $1; n += $2; next }
        { hits += $1 * $2; n += $2 }
        END {
          if (kind == "seeds" || kind == "keeper") { m = s / n; v = (ss - n * m * m) / (n - 1); printf "%.6f %.6f\n", m, sqrt((v > 0) ? v : 0) / sqrt(n) }
          else { p = hits / n; printf "%.6f %.6f\n", p, sqrt(p * (1 - p) / n) }
        }' <<<"$values")
    done
    awk -v name="$name" -v fig="$m" -v a="${mean[TWO_PIECES]}" -v sa="${se[TWO_PIECES]}" \
        -v b="${mean[$against]}" -v sb="${se[$against]}" 'BEGIN {
      d = a - b; s = sqrt(sa * sa + sb * sb)
      printf "%-44s %-14s %12.4f %12.4f %12.4f %12.4f %+10.4f %6.2f\n", name, fig, a, sa, b, sb, d, (s > 0 ? d / s : 0) }'
    unset mean se
  done
done
