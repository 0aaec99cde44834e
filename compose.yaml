# A one-machine demo of the image (Dockerfile): a coordinator training the smoke run and two
# workers, talking DDS over the compose network's addresses. `docker compose up`; the
# outputs land in ./runs/compose-smoke. Each service says its own address (CGNP_DDS_ADDRESS)
# and where the coordinator is (CGNP_DDS_PEER), for configs/dds/lan.xml.
services:
  coordinator:
    build: .
    command: ["coordinator", "train", "--config", "/usr/share/cgnp/smoke.textproto",
              "--out", "/runs/compose-smoke", "--force"]
    environment: {CGNP_DDS_ADDRESS: 172.28.0.10, CGNP_DDS_PEER: 172.28.0.10, CGNP_DOMAIN: "0"}
    volumes: ["./runs:/runs"]
    networks: {cgnp: {ipv4_address: 172.28.0.10}}
  worker1:
    build: .
    environment: {CGNP_DDS_ADDRESS: 172.28.0.11, CGNP_DDS_PEER: 172.28.0.10, CGNP_THREADS: "1", CGNP_DOMAIN: "0"}
    networks: {cgnp: {ipv4_address: 172.28.0.11}}
  worker2:
    build: .
    environment: {CGNP_DDS_ADDRESS: 172.28.0.12, CGNP_DDS_PEER: 172.28.0.10, CGNP_THREADS: "1", CGNP_DOMAIN: "0"}
    networks: {cgnp: {ipv4_address: 172.28.0.12}}
networks:
  cgnp:
    ipam: {config: [{subnet: 172.28.0.0/24}]}
