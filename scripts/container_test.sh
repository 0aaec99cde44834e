#!/usr/bin/env bash
# The opt-in container test (README "Containers"; not in scripts/test.sh nor ctest's suite):
#   1. a Debian bookworm base made by mmdebstrap from this machine's apt sources, imported as
#      debian:bookworm (kept when it exists; --rebuild-base makes it again);
#   2. the image, built with podman (Dockerfile; --format docker keeps the HEALTHCHECK);
#   3. the image's entry point: --help, bare flags, the healthcheck;
#   4. a coordinator and two workers of the image in a pod whose only network is loopback;
#      one worker is killed mid-run; the outputs (best network, generations.csv, summary
#      without timings) must equal an in-process run of the same config on the host build;
#   5. a host-built coordinator with image workers: the workers run with --network host and
#      the loopback-only DDS config (interface lo, multicast off, peer 127.0.0.1, checked in the
#      image before they start), on a domain of their own; same comparison;
#   6. a worker advertising another build fingerprint is refused by the host coordinator with
#      one log line.
# Every DDS participant uses configs/dds/loopback.xml: nothing is sent beyond loopback.
#
#   scripts/container_test.sh [--rebuild-base] [--keep]
#
# Host binaries: $CGNP_BIN_DIR, else build/bin (built when missing, scripts/lib/setup.sh).
# CGNP_TEST_IMAGE=NAME tests that image as it is instead of building one.
# Exit status: 0 passed, 1 a check failed, 2 bad usage, 77 missing tools or a container
# engine that cannot start containers here (the message names what to install or set).
set -euo pipefail
export CI=true
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib/setup.sh"

rebuild_base=0 keep=0
for arg in "$@"; do
  case "$arg" in
    --rebuild-base) rebuild_base=1 ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "container_test: unknown argument '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

skip() { echo "container_test: SKIPPED: $*" >&2; exit 77; }
fail() { echo "container_test: FAILED: $*" >&2; exit 1; }
step() { printf '[%4ds] %s\n' "$SECONDS" "$*"; }

for tool in podman mmdebstrap python3; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: apt-get install $tool)"
done

image=cgnp:container-test
tag=$$
pod=cgnp-test-$tag
work=$(mktemp -d /tmp/cgnp-container-test.XXXXXX)
cleanup() {
  podman pod rm -f "$pod" >/dev/null 2>&1 || true
  podman rm -f "cgnp-host-w1-$tag" "cgnp-host-w2-$tag" "cgnp-bad-$tag" >/dev/null 2>&1 || true
  if [ "$keep" = 1 ]; then echo "container_test: kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

conf="/etc/containers/containers.conf (or ~/.config/containers/containers.conf)"
if ! info=$(podman info 2>&1 >/dev/null); then
  skip "podman does not work here ($info). Where its OCI runtime is missing or fails (crun here), set, in $conf:
  [engine]
  runtime = \"runc\"
(and apt-get install runc)"
fi

# 1. The base image.
if [ "$rebuild_base" = 1 ] || ! podman image exists debian:bookworm; then
  step "base: mmdebstrap --variant=apt bookworm (this machine's apt sources)"
  start=$SECONDS
  mmdebstrap --quiet --variant=apt bookworm "$work/bookworm.tar" </dev/null
  podman import --quiet "$work/bookworm.tar" debian:bookworm >/dev/null
  rm -f "$work/bookworm.tar"
  step "base: imported as debian:bookworm in $((SECONDS - start)) s"
fi

# Can this engine start a container at all? Name the host setting when it cannot.
if ! probe=$(podman run --rm --network none debian:bookworm true 2>&1); then
  case "$probe" in
    *rlimit*)
      skip "podman cannot set the containers' rlimits here ($probe). Set, in $conf:
  [containers]
  default_ulimits = [\"nofile=$(ulimit -Hn):$(ulimit -Hn)\", \"nproc=N:N\"]
with values this host allows (nofile at most 'ulimit -Hn' = $(ulimit -Hn); nproc=32768 worked where 'ulimit -Hu' was 96357)" ;;
    *)
      skip "podman cannot start a container here ($probe). Where crun fails, set, in $conf:
  [engine]
  runtime = \"runc\"
(and install runc); where rlimits fail, [containers] default_ulimits" ;;
  esac
fi

# 2. The image ($CGNP_TEST_IMAGE: that image as it is, no build).
if [ -n "${CGNP_TEST_IMAGE:-}" ]; then
  image=$CGNP_TEST_IMAGE
  step "image: $image as it is (CGNP_TEST_IMAGE)"
else
  step "image: podman build --format docker -t $image"
  start=$SECONDS
  commit=$(git -C "$CGNP_ROOT" rev-parse --short=12 HEAD 2>/dev/null || true)
  podman build --quiet --format docker --build-arg "CGNP_GIT_COMMIT=$commit" -t "$image" "$CGNP_ROOT" >"$work/build.log" 2>&1 \
    || { tail -30 "$work/build.log" >&2; fail "podman build (log above)"; }
  step "image: built in $((SECONDS - start)) s, $(podman image inspect --format '{{.Size}}' "$image") bytes"
  revision=$(podman image inspect --format '{{index .Config.Labels "org.opencontainers.image.revision"}}' "$image")
  [ "$revision" = "$commit" ] || fail "the image's revision label is '$revision', not '$commit'"
fi

bin=$(cgnp_binaries)
[ -x "$bin/cgnp-coordinator" ] && [ -x "$bin/cgnp-worker" ] || fail "no host build in $bin"

# 3. The entry point.
help=$(podman run --rm --network none "$image" --help) || fail "podman run $image --help exited $?"
grep -q -- '--threads' <<<"$help" || fail "--help does not list the worker's flags"
for user in cgnp-worker cgnp-coordinator; do
  podman run --rm --network none --entrypoint /bin/sh "$image" -c "file=\$(command -v $user); test -x \$file" \
    || fail "$user is not on the image's PATH"
done
[ "$(podman image inspect --format '{{.Config.User}}' "$image")" != "" ] || fail "the image runs as root"
podman image inspect --format '{{.Config.Healthcheck}}' "$image" | grep -q health || fail "the image has no HEALTHCHECK"

# The run: the smoke network, long enough to kill a worker in the middle. Its networks and
# scenarios are copied next to it, so that the host and the containers read the same text.
cfg=$work/cfg
mkdir -p "$cfg" "$work/out"
chmod a+rwx "$work/out"
cp -r "$CGNP_ROOT/configs/networks" "$CGNP_ROOT/configs/scenarios" "$cfg/"
cat >"$cfg/run.textproto" <<'EOF'
name: "container-test"
network: "networks/goal_defending.textproto"
scenario: "scenarios/smoke_goal_defending.textproto"
seed: 3
evaluation_seed: 7
ga { population: 32 generations: 40 p_crossover: 0.6 p_mutation: 0.08 }
hill_climbing { top_fraction: 0.125 max_rounds: 2 }
EOF
chmod -R a+rX "$cfg"

step "reference: cgnp-coordinator train --in-process (host build)"
start=$SECONDS
"$bin/cgnp-coordinator" train --config "$cfg/run.textproto" --out "$work/out/in-process" --in-process --threads 2 \
  >"$work/in-process.log" 2>&1 || { tail -20 "$work/in-process.log" >&2; fail "the in-process run"; }
step "reference: $((SECONDS - start)) s"

# normalised OUT: best.textproto, generations.csv without its seconds column, summary.json
# without wall_seconds, workers_seen and dispatch (tests/support/normalised_outputs.h), nor
# config_path (the containers read the config at /cfg; its content hash stays).
normalised() {
  python3 - "$1" <<'EOF'
import csv, json, sys
out = sys.argv[1]
print(open(out + "/best.textproto").read())
rows = list(csv.reader(open(out + "/generations.csv")))
keep = [i for i, name in enumerate(rows[0]) if name != "seconds"]
for row in rows:
    print(",".join(row[i] for i in keep))
summary = json.load(open(out + "/summary.json"))
for key in ("wall_seconds", "workers_seen", "dispatch", "config_path"):
    summary.pop(key, None)
print(json.dumps(summary, sort_keys=True, indent=1))
EOF
}
same_as_in_process() {
  normalised "$work/out/in-process" >"$work/in-process.txt"
  normalised "$1" >"$work/$2.txt" || fail "$2: no complete outputs in $1"
  diff -u "$work/in-process.txt" "$work/$2.txt" >&2 || fail "$2: the outputs differ from the in-process run's"
  step "$2: best network, generations.csv and summary equal the in-process run's"
}
# generations_done OUT: rows of generations.csv written so far.
generations_done() {
  local n=1
  [ -f "$1/generations.csv" ] && n=$(wc -l <"$1/generations.csv")
  echo $((n - 1))
}
# ga_generation CONTAINER: the last GA generation its coordinator's progress lines show
# (generations.csv is written at the end).
ga_generation() {
  local g
  g=$(podman logs "$1" 2>&1 | grep -oE '^ga +[0-9]+/' | tail -1 | grep -oE '[0-9]+' || true)
  echo "${g:-0}"
}
# wait_generation CONTAINER N: until its coordinator is at GA generation N.
wait_generation() {
  local deadline=$((SECONDS + 600))
  while [ "$(ga_generation "$1")" -lt "$2" ]; do
    [ $SECONDS -lt $deadline ] || fail "$1: no GA generation $2 after 600 s"
    sleep 0.2
  done
}

# 4. Everything in a pod with loopback only.
step "pod: podman pod create --network none; coordinator + 2 workers, one killed mid-run"
start=$SECONDS
podman pod create --network none --name "$pod" >/dev/null
run_in_pod() { podman run -d --pod "$pod" -v "$cfg:/cfg:ro" -v "$work/out:/runs" "$@"; }
run_in_pod --name "$pod-w1" "$image" --threads 1 --worker-id pod-w1 >/dev/null   # bare flags: the worker's
run_in_pod --name "$pod-w2" --user 65534 --read-only "$image" worker --threads 1 --worker-id pod-w2 >/dev/null
podman healthcheck run "$pod-w2" >/dev/null || fail "the healthcheck of a running worker failed"
run_in_pod --name "$pod-coordinator" "$image" coordinator train --config /cfg/run.textproto --out /runs/pod >/dev/null
wait_generation "$pod-coordinator" 5
podman kill "$pod-w2" >/dev/null
step "pod: worker pod-w2 killed at GA generation $(ga_generation "$pod-coordinator") of 40"
status=$(podman wait "$pod-coordinator")
podman logs "$pod-coordinator" >"$work/pod-coordinator.log" 2>&1 || true
[ "$status" = 0 ] || { tail -20 "$work/pod-coordinator.log" >&2; fail "the pod's coordinator exited $status"; }
grep -q 'worker pod-w2 joined' "$work/pod-coordinator.log" || fail "pod-w2 never joined the run"
gone=$(grep -o 'worker pod-w2 is gone; its [0-9]* tasks go to others' "$work/pod-coordinator.log") \
  || fail "the coordinator did not see pod-w2 go"
step "pod: coordinator: $gone"
podman logs "$pod-w1" >"$work/pod-w1.log" 2>&1 || true
step "pod: run done in $((SECONDS - start)) s"
same_as_in_process "$work/out/pod" pod
podman pod rm -f "$pod" >/dev/null

# 5. A host-built coordinator and image workers. --network host only with the loopback
# config, which the image must hold as it is in the sources.
loopback=/usr/share/cgnp/dds/loopback.xml
podman run --rm --network none --entrypoint cat "$image" "$loopback" >"$work/loopback.xml"
cmp -s "$work/loopback.xml" "$CGNP_ROOT/configs/dds/loopback.xml" || fail "the image's $loopback is not configs/dds/loopback.xml"
for must in '<NetworkInterface name="lo"/>' '<AllowMulticast>false</AllowMulticast>' '<Peer address="127.0.0.1"/>'; do
  grep -qF "$must" "$work/loopback.xml" || fail "$loopback lacks $must"
done
domain=$((150 + tag % 80))   # away from the default domain 0 other runs on this host use
step "host: host-built coordinator (domain $domain, loopback.xml) + 2 image workers (--network host, loopback.xml)"
start=$SECONDS
host_worker() {
  podman run -d --network host -e "CYCLONEDDS_URI=file://$loopback" -e "CGNP_DOMAIN=$domain" --name "$1" "$image" \
    --threads 1 --worker-id "$1" "${@:2}" >/dev/null
}
host_worker "cgnp-host-w1-$tag"
host_worker "cgnp-host-w2-$tag"
"$bin/cgnp-coordinator" train --config "$cfg/run.textproto" --out "$work/out/host" --domain "$domain" \
  --dds-config "$CGNP_ROOT/configs/dds/loopback.xml" >"$work/host-coordinator.log" 2>&1 \
  || { tail -20 "$work/host-coordinator.log" >&2; fail "the host coordinator with image workers"; }
step "host: run done in $((SECONDS - start)) s"
step "host: coordinator $(grep -o -m1 'fingerprint "[^"]*", commit [^ )]*' "$work/host-coordinator.log")"
step "host: image worker $(podman logs "cgnp-host-w1-$tag" 2>&1 | grep -o -m1 'build .*(commit [^)]*)')"
same_as_in_process "$work/out/host" host
podman rm -f "cgnp-host-w1-$tag" "cgnp-host-w2-$tag" >/dev/null

# 6. A build that could evaluate differently is refused.
step "fingerprint: an image worker advertising another fingerprint"
host_worker "cgnp-bad-$tag" --test-fingerprint "cgnp eval 0000000000000000 / another toolchain"
refused=0
timeout 20 "$bin/cgnp-coordinator" train --config "$cfg/run.textproto" --out "$work/out/refused" --domain "$domain" \
  --dds-config "$CGNP_ROOT/configs/dds/loopback.xml" >"$work/refused.log" 2>&1 || refused=$?
podman rm -f "cgnp-bad-$tag" >/dev/null
grep -q 'another toolchain" differs from' "$work/refused.log" \
  || { tail -20 "$work/refused.log" >&2; fail "the coordinator logged no refusal of the other fingerprint"; }
[ "$(generations_done "$work/out/refused")" = 0 ] || fail "the coordinator used a worker of another fingerprint"
step "fingerprint: refused ($(grep -i -m1 'another toolchain' "$work/refused.log" | cut -c1-160)); coordinator stopped with status $refused"
step "container test passed in $SECONDS s"
