# One image with both programs: a worker by default, the coordinator on request
# (README, "Scale out"). Built from Debian bookworm with the very package list and setup
# code the scripts use (scripts/packages.txt, its build and runtime sections, and
# scripts/lib/setup.sh), so they cannot drift.
#
#   docker build -t cgnp .
#   docker run --rm --network host -e CGNP_DDS_ADDRESS=10.0.0.12 -e CGNP_DDS_PEER=10.0.0.10 cgnp
#   docker run --rm --network host -v $PWD/runs:/runs -e CGNP_DDS_ADDRESS=10.0.0.10 \
#     -e CGNP_DDS_PEER=10.0.0.10 cgnp coordinator train --config /usr/share/cgnp/smoke.textproto --out /runs/smoke
#
# Environment: CYCLONEDDS_URI (a DDS config; default: /usr/share/cgnp/dds/lan.xml when
# CGNP_DDS_ADDRESS is set, else loopback, inside the container only), CGNP_DDS_ADDRESS and
# CGNP_DDS_PEER (for lan.xml), CGNP_THREADS (worker threads), CGNP_DOMAIN (DDS domain).
FROM debian:bookworm
COPY . /src
# `cmake --install` puts the programs and the entry point in /usr/bin and the configs in
# /usr/share/cgnp, where the programs and the entry point look for them.
RUN bash -c 'source /src/scripts/lib/setup.sh && cgnp_ensure_packages build runtime && cgnp_build /src/build -DBUILD_TESTING=OFF' \
 && cmake --install /src/build --prefix /usr \
 && rm -rf /src/build && rm -rf /var/lib/apt/lists/*
ENTRYPOINT ["/usr/bin/cgnp-entrypoint"]
CMD ["worker"]
