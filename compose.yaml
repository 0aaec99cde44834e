# A one-machine demo of the image (Dockerfile): a coordinator training the smoke run and two
# workers. Compose-spec keys only; tested with Debian's podman-compose 1.0.3 and
# docker-compose 1.29 (README, "Containers"):
#
#   mkdir -p runs && chmod a+rwx runs     # the containers run as uid 10001
#   podman-compose up --exit-code-from coordinator; podman-compose down
#   docker-compose up --exit-code-from coordinator; docker-compose down
#
# `up` returns with the coordinator's exit status once the run ends (docker-compose stops the
# workers then; podman-compose 1.0.3 leaves them running until `down`, and its `down` leaves
# the network, <folder>_cgnp, for `podman network rm`). The outputs land in ./runs/compose-smoke.
#
# One image, built once, by the coordinator's service; the workers use it by name. DDS:
# configs/dds/lan.xml with multicast off; each container takes its own address on the
# compose network (CGNP_DDS_ADDRESS=auto, the entry point) and discovers the others through
# the coordinator's service name (CGNP_DDS_PEER, resolved by the engine's DNS). The network
# is `internal`: no route leaves it, and no subnet is fixed.
services:
  coordinator:
    build: .
    image: cgnp
    command: ["coordinator", "train", "--config", "/usr/share/cgnp/smoke.textproto",
              "--out", "/runs/compose-smoke", "--force"]
    environment: {CGNP_DDS_ADDRESS: auto, CGNP_DDS_PEER: coordinator, CGNP_DOMAIN: "0"}
    volumes: ["./runs:/runs"]
    networks: [cgnp]
  worker1:
    image: cgnp
    depends_on: [coordinator]
    command: ["worker", "--worker-id", "compose-worker1"]
    environment: {CGNP_DDS_ADDRESS: auto, CGNP_DDS_PEER: coordinator, CGNP_THREADS: "1", CGNP_DOMAIN: "0"}
    networks: [cgnp]
  worker2:
    image: cgnp
    depends_on: [coordinator]
    command: ["worker", "--worker-id", "compose-worker2"]
    environment: {CGNP_DDS_ADDRESS: auto, CGNP_DDS_PEER: coordinator, CGNP_THREADS: "1", CGNP_DOMAIN: "0"}
    networks: [cgnp]
networks:
  cgnp:
    internal: true
