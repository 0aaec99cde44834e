#!/bin/sh
# The container image's entry point (Dockerfile), usable outside a container too:
#   worker [ARGS]          cgnp-worker serve ARGS (the default)
#   coordinator ARGS       cgnp-coordinator ARGS
#   anything else          run as given
# With no CYCLONEDDS_URI and CGNP_DDS_ADDRESS set, DDS runs over configs/dds/lan.xml on that
# address (discovery through CGNP_DDS_PEER, the coordinator's host; default: itself).
# CGNP_THREADS and CGNP_DOMAIN are read by the programs themselves.
set -e
configs=${CGNP_CONFIG_DIR:-/usr/share/cgnp}
if [ -z "${CYCLONEDDS_URI:-}" ] && [ -n "${CGNP_DDS_ADDRESS:-}" ]; then
  export CGNP_DDS_PEER=${CGNP_DDS_PEER:-$CGNP_DDS_ADDRESS}
  export CYCLONEDDS_URI="file://$configs/dds/lan.xml"
fi
command=${1:-worker}
[ $# -gt 0 ] && shift
case "$command" in
  worker) exec cgnp-worker serve "$@" ;;
  coordinator) exec cgnp-coordinator "$@" ;;
  *) exec "$command" "$@" ;;
esac
