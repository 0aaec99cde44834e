#!/usr/bin/env bash
# Measures the dashboard's CPU beside the run it watches (issue 16: at most 3% of the CPU of
# the run, the browser excluded):
#
#   ./scripts/dashboard_cpu.sh [--config FILE] [--preset NAME] [--seconds N] [--domain D] [--beside DIR]
#
# On loopback DDS only (configs/dds/loopback.xml, every participant): 2 workers, a
# coordinator training FILE (default configs/stages/defending.textproto at preset quick) into
# a folder below a temporary --runs, and `cgnp-coordinator dashboard --runs` that folder
# watching it live. From the moment the run shows on the dashboard until it ends (at most N
# seconds, default 600: then it is interrupted), two page loops poll the dashboard as the
# run page and the runs page do (app.js: the next fetch 2 s after the last answered): curl
# of /api/run?id=dds/ID and of /api/runs. It reads utime + stime (/proc/PID/stat) of the
# dashboard, the coordinator and the workers at both ends of that window (the coordinator's
# every 0.2 s, its last reading before it exits), stops them all and prints the CPU of each
# side, over the window and since each process started, and the ratio dashboard / run
# (coordinator + workers). curl's own CPU is the browser's share and is not counted.
# --beside DIR copies the run folders in DIR into --runs first: every poll walks them too, as
# a dashboard on a pipeline's folder does (each answer reads the folders below --runs). Binaries: $CGNP_BIN_DIR,
# else build/bin after building (scripts/lib/setup.sh). Exit status 0 when measured, 1 when
# a process ended early or the run never showed.
set -euo pipefail
source "$(dirname "$0")/lib/setup.sh"

config=$CGNP_ROOT/configs/stages/defending.textproto
preset=quick
seconds=600
domain=${CGNP_DOMAIN:-217}
beside=""
while [ $# -gt 0 ]; do
  case "$1" in
    --config) config=$2; shift 2 ;;
    --preset) preset=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --beside) beside=$2; shift 2 ;;
    *) echo "dashboard_cpu.sh: unknown flag $1 (--config FILE, --preset NAME, --seconds N, --domain D, --beside DIR)" >&2
       exit 2 ;;
  esac
done

bin=$(cgnp_binaries)
dds=$CGNP_ROOT/configs/dds/loopback.xml
work=$(mktemp -d)
pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  [ -n "${CGNP_KEEP:-}" ] || rm -rf "$work"
}
trap stop_all EXIT

# utime + stime of PID in clock ticks (fields 14 and 15 of /proc/PID/stat, counted after the
# command name's closing parenthesis, which may hold spaces).
ticks() {
  local stat
  stat=$(cat "/proc/$1/stat") || { echo "dashboard_cpu.sh: process $1 is gone" >&2; exit 1; }
  stat=${stat##*) }
  set -- $stat
  echo $(( ${12} + ${13} ))
}

mkdir -p "$work/runs"
[ -z "$beside" ] || cp -r "$beside"/. "$work/runs/"
folders=$(find "$work/runs" -mindepth 1 -maxdepth 3 -type d | wc -l)
"$bin/cgnp-coordinator" dashboard --runs "$work/runs" --listen 127.0.0.1:0 --domain "$domain" \
  --dds-config "$dds" > "$work/dashboard.log" 2>&1 &
dashboard=$!; pids+=("$dashboard")
for w in 1 2; do
  "$bin/cgnp-worker" serve --threads 1 --worker-id "cpu-w$w" --domain "$domain" --dds-config "$dds" \
    > "$work/w$w.log" 2>&1 &
  pids+=("$!")
done
workers=("${pids[1]}" "${pids[2]}")
"$bin/cgnp-coordinator" train --config "$config" --preset "$preset" --out "$work/runs/live" --domain "$domain" \
  --dds-config "$dds" > "$work/coordinator.log" 2>&1 &
coordinator=$!; pids+=("$coordinator")

url=""
for _ in $(seq 100); do
  url=$(sed -n 's/^cgnp-coordinator dashboard: \(http:[^ ]*\)$/\1/p' "$work/dashboard.log")
  [ -n "$url" ] && break
  sleep 0.1
done
[ -n "$url" ] || { echo "dashboard_cpu.sh: the dashboard printed no URL:" >&2; cat "$work/dashboard.log" >&2; exit 1; }
id=""
for _ in $(seq 600); do
  id=$(curl -s "${url}api/runs" | sed -n 's/.*"id": *"\(dds\/[^"]*\)".*/\1/p' | head -n 1)
  [ -n "$id" ] && break
  sleep 0.1
done
[ -n "$id" ] || { echo "dashboard_cpu.sh: the run never showed live" >&2; tail "$work/coordinator.log" >&2; exit 1; }

poll() {   # poll PATH: as the page does, the next request 2 s after the last answer
  while true; do curl -s -o /dev/null "${url}$1"; sleep 2; done
}
poll "api/run?id=${id//\//%2F}" & pids+=("$!")
poll "api/runs" & pids+=("$!")

worker_ticks() { local sum=0 pid; for pid in "${workers[@]}"; do sum=$(( sum + $(ticks "$pid") )); done; echo "$sum"; }
d0=$(ticks "$dashboard"); c0=$(ticks "$coordinator"); w0=$(worker_ticks); t0=$(date +%s.%N)
# Until the run ends (or the window closes): the coordinator's ticks are read every 0.2 s,
# since they cannot be read once it has exited; the workers and the dashboard live on.
c1=$c0
end=$(( $(date +%s) + seconds ))
while kill -0 "$coordinator" 2>/dev/null && [ "$(date +%s)" -lt "$end" ]; do
  c=$(ticks "$coordinator" 2>/dev/null) && c1=$c
  sleep 0.2
done
d1=$(ticks "$dashboard"); w1=$(worker_ticks); t1=$(date +%s.%N)
kill -0 "$coordinator" 2>/dev/null && ended="the window closed; the run was interrupted" || ended="the run ended"
r0=$(( c0 + w0 )); r1=$(( c1 + w1 ))
hz=$(getconf CLK_TCK)
awk -v d0="$d0" -v d1="$d1" -v r0="$r0" -v r1="$r1" -v t0="$t0" -v t1="$t1" -v hz="$hz" \
    -v config="$config" -v preset="$preset" -v ended="$ended" -v folders="$folders" 'BEGIN {
  wall = t1 - t0; dw = (d1 - d0) / hz; rw = (r1 - r0) / hz; da = d1 / hz; ra = r1 / hz
  printf "run: %s --preset %s, coordinator + 2 workers (1 thread each) on loopback DDS\n", config, preset
  printf "dashboard: --runs with %d folders besides the run'"'"'s own\n", folders
  printf "window: %.1f s from the run showing live until %s; the run page and the runs page polled every 2 s\n", wall, ended
  printf "dashboard CPU %.2f s, run CPU %.2f s: %.2f%% of the run (%.2f%% of one core)\n", dw, rw, 100 * dw / rw, 100 * dw / wall
  printf "since start: dashboard %.2f s, run %.2f s: %.2f%%\n", da, ra, 100 * da / ra
}'
