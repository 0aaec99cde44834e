#!/usr/bin/env bash
# Hosts of one's own on this machine, for trying (and testing) a run across machines: each
# host is a network namespace with one interface, all joined by a bridge that lives in a
# namespace of its own. Nothing is connected to a real interface, so no packet leaves them.
#
#   scripts/hosts.sh demo [N]     N hosts (default 3), a smoke run with the coordinator on
#                                 host 0 and a worker on each other host; everything is
#                                 made inside `unshare --net --mount` and gone afterwards
#   scripts/hosts.sh up N         make hosts cgnp-h0 .. cgnp-h<N-1> (10.231.0.1, .2, ...)
#   scripts/hosts.sh down         remove them (and the bridge's namespace)
#   scripts/hosts.sh cut H        take host H's link down (H: 0, 1, ...)
#   scripts/hosts.sh mend H       bring it back up
#   scripts/hosts.sh run H CMD..  run CMD on host H, with CYCLONEDDS_URI set to
#                                 configs/dds/lan.xml for that host
#
# Needs root (or CAP_NET_ADMIN and CAP_SYS_ADMIN); exits 77 with the reason when network
# namespaces cannot be made here. Namespaces made by `up` outside a sandbox stay until
# `down`: prefer `demo`, or run under `unshare --net --mount` as the tests do.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
switch=cgnp-switch
subnet=10.231.0

address() { echo "$subnet.$(( $1 + 1 ))"; }
host() { echo "cgnp-h$1"; }

can_make_namespaces() {
  local why
  if ! why=$(ip netns add cgnp-probe 2>&1); then
    echo "hosts.sh: cannot make network namespaces here: $why" >&2
    exit 77
  fi
  ip netns del cgnp-probe
}

up() {
  local n=$1 i
  can_make_namespaces
  ip netns add "$switch"
  ip -n "$switch" link add br0 type bridge
  ip -n "$switch" link set br0 up
  for (( i = 0; i < n; i++ )); do
    ip netns add "$(host "$i")"
    ip -n "$(host "$i")" link set lo up
    ip link add "cgnp-v$i" netns "$(host "$i")" type veth peer name "port$i" netns "$switch"
    ip -n "$(host "$i")" link set "cgnp-v$i" name eth0
    ip -n "$(host "$i")" addr add "$(address "$i")/24" dev eth0
    ip -n "$(host "$i")" link set eth0 up
    ip -n "$switch" link set "port$i" master br0 up
  done
}

down() {
  local ns
  for ns in $(ip netns list | awk '{print $1}' | grep -E '^cgnp-(h[0-9]+|switch)$' || true); do
    ip netns pids "$ns" | xargs -r kill -9 2>/dev/null || true
    ip netns del "$ns"
  done
}

run_on() {
  local h=$1; shift
  CYCLONEDDS_URI="file://$root/configs/dds/lan.xml" CGNP_DDS_ADDRESS=$(address "$h") CGNP_DDS_PEER=$(address 0) \
    exec ip netns exec "$(host "$h")" "$@"
}

# A private mount namespace and network namespace for everything `demo` makes: when the
# script ends, however it ends, the namespaces go with it.
sandboxed() {
  mount --make-rprivate /
  mkdir -p /run/netns
  mount -t tmpfs cgnp-netns /run/netns
}

demo() {
  local n=${1:-3} bin=${CGNP_BIN_DIR:-$root/build/bin} i
  if [ -z "${CGNP_HOSTS_SANDBOX:-}" ]; then
    can_make_namespaces
    CGNP_HOSTS_SANDBOX=1 exec unshare --net --mount --fork "$0" demo "$n"
  fi
  sandboxed
  up "$n"
  out=$(mktemp -d /tmp/cgnp-hosts-demo.XXXXXX)
  trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
  for (( i = 1; i < n; i++ )); do
    "$0" run "$i" "$bin/cgnp-worker" serve --threads 1 --worker-id "host$i" > "$out/worker$i.log" 2>&1 &
  done
  echo "== coordinator on $(host 0) ($(address 0)), workers on hosts 1..$(( n - 1 ))"
  "$0" run 0 "$bin/cgnp-coordinator" train --config "$root/configs/smoke.textproto" --out "$out/run"
  echo "== outputs and logs in $out"
  grep -h '"workers_seen"' "$out/run/summary.json"
}

case "${1:-}" in
  demo) shift; demo "$@" ;;
  up) [ $# -eq 2 ] || { echo "usage: hosts.sh up N" >&2; exit 2; }; up "$2" ;;
  down) down ;;
  cut) ip -n "$(host "$2")" link set eth0 down ;;
  mend) ip -n "$(host "$2")" link set eth0 up ;;
  run) shift; h=$1; shift; run_on "$h" "$@" ;;
  -h|--help|"") sed -n '2,20p' "$0" ;;
  *) echo "hosts.sh: unknown command $1 (see --help)" >&2; exit 2 ;;
esac
