#!/bin/sh
# The container image's entry point (Dockerfile; installed as bin/cgnp-entrypoint by
# `cmake --install`), usable outside a container too:
#   worker [ARGS]          cgnp-worker serve ARGS (the default)
#   -FLAG ...              the same: bare flags go to the worker (`podman run cgnp --threads 2`)
#   coordinator ARGS       cgnp-coordinator ARGS
#   help, --help, -h       this usage and the worker's flags
#   health                 the image's HEALTHCHECK: exit 0 while PID 1 is cgnp-worker or
#                          cgnp-coordinator and neither a zombie nor stopped
#   anything else          run as given
# With no CYCLONEDDS_URI and CGNP_DDS_ADDRESS set, DDS runs over dds/lan.xml of the configs
# on that address (discovery through CGNP_DDS_PEER, the coordinator's host or service name;
# default: itself); CGNP_DDS_ADDRESS=auto takes the first address `hostname -I` lists.
# Otherwise the programs' own default, dds/loopback.xml (lo only, no multicast).
# The configs are CGNP_CONFIG_DIR, else the installed share/cgnp beside this script's bin/,
# else the source tree's configs/. CGNP_THREADS and CGNP_DOMAIN are read by the programs.
set -e
here=$(cd "$(dirname "$0")" && pwd)
if [ -n "${CGNP_CONFIG_DIR:-}" ]; then configs=$CGNP_CONFIG_DIR
elif [ -d "$here/../share/cgnp" ]; then configs=$here/../share/cgnp
else configs=$here/../configs
fi
# CGNP_DDS_ADDRESS=auto: this container's first address that is not loopback (compose.yaml,
# where the engine assigns the addresses).
if [ "${CGNP_DDS_ADDRESS:-}" = auto ]; then
  CGNP_DDS_ADDRESS=$(hostname -I 2>/dev/null | awk '{print $1}')
  if [ -z "$CGNP_DDS_ADDRESS" ]; then
    echo "cgnp-entrypoint: CGNP_DDS_ADDRESS=auto, but this host has no address besides loopback" >&2
    exit 2
  fi
  export CGNP_DDS_ADDRESS
fi
if [ -z "${CYCLONEDDS_URI:-}" ] && [ -n "${CGNP_DDS_ADDRESS:-}" ]; then
  export CGNP_DDS_PEER=${CGNP_DDS_PEER:-$CGNP_DDS_ADDRESS}
  export CYCLONEDDS_URI="file://$configs/dds/lan.xml"
fi
# The programs installed beside this script, else the ones on PATH.
program() { if [ -x "$here/$1" ]; then echo "$here/$1"; else echo "$1"; fi; }
usage() {
  cat <<EOF
Usage: cgnp-entrypoint [worker] [WORKER FLAGS...]   evaluate genomes (the default)
       cgnp-entrypoint coordinator ARGS...         cgnp-coordinator ARGS (--help for its commands)
       cgnp-entrypoint health                      exit 0 while the container's program runs
       cgnp-entrypoint COMMAND ARGS...             run COMMAND as given
Environment: CYCLONEDDS_URI, CGNP_DDS_ADDRESS, CGNP_DDS_PEER, CGNP_THREADS, CGNP_DOMAIN.
Configs: $configs

EOF
  exec "$(program cgnp-worker)" serve --help
}
health() {
  [ -r /proc/1/stat ] || { echo "health: no /proc/1/stat" >&2; exit 1; }
  # /proc/1/stat: PID (COMM) STATE ...; COMM is at most 15 characters.
  stat=$(cat /proc/1/stat)
  comm=${stat#*\(}; comm=${comm%%)*}
  state=${stat##*) }; state=${state%% *}
  case "$comm" in cgnp-worker|cgnp-coordinat*) ;; *) echo "health: PID 1 is $comm" >&2; exit 1 ;; esac
  case "$state" in Z|T|t|X) echo "health: $comm is in state $state" >&2; exit 1 ;; esac
  exit 0
}
command=${1:-worker}
[ $# -gt 0 ] && shift
case "$command" in
  help|--help|-h) usage ;;
  health) health ;;
  worker) exec "$(program cgnp-worker)" serve "$@" ;;
  coordinator) exec "$(program cgnp-coordinator)" "$@" ;;
  -*) exec "$(program cgnp-worker)" serve "$command" "$@" ;;
  *) exec "$command" "$@" ;;
esac
