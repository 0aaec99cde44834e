# One image with both programs: a worker by default, the coordinator on request
# (README, "Containers"). Built from Debian bookworm with the very package list and setup
# code the scripts use (scripts/packages.txt, its build and runtime sections, and
# scripts/lib/setup.sh), so they cannot drift.
#
#   podman build --format docker -t cgnp .      (docker build -t cgnp .)
#   podman run --rm cgnp --help
#   podman run --rm --network host -e CGNP_DDS_ADDRESS=10.0.0.12 -e CGNP_DDS_PEER=10.0.0.10 cgnp --threads 2
#
# `--format docker` keeps the HEALTHCHECK: podman's default OCI format has no field for it.
# Two stages: `build` has the toolchain and the -dev packages and builds the two programs
# only (BUILD_TESTING=OFF, the host's build type and flags: the same build fingerprint as a
# host build of the same sources, cmake/build_fingerprint.cmake); the final stage has the
# runtime libraries, the two stripped programs, the entry point and the configs.
#
# Environment: CGNP_GIT_COMMIT (the commit built, when given), CYCLONEDDS_URI (a DDS config; default: /usr/share/cgnp/dds/lan.xml when
# CGNP_DDS_ADDRESS is set, else loopback, inside the container only), CGNP_DDS_ADDRESS and
# CGNP_DDS_PEER (for lan.xml), CGNP_THREADS (worker threads), CGNP_DOMAIN (DDS domain).
ARG CGNP_BASE=debian:bookworm

FROM ${CGNP_BASE} AS build
# The package layer first, from the package list alone: an edit of the sources reuses it.
COPY scripts/packages.txt /src/scripts/packages.txt
COPY scripts/lib/setup.sh /src/scripts/lib/setup.sh
RUN bash -c 'source /src/scripts/lib/setup.sh && cgnp_ensure_packages build' \
 && rm -rf /var/lib/apt/lists/*
# What the two programs are built from, and nothing else: an edit of the tests, the docs or
# the other scripts rebuilds nothing.
COPY CMakeLists.txt /src/
COPY cmake /src/cmake
COPY idl /src/idl
COPY common /src/common
COPY worker /src/worker
COPY coordinator /src/coordinator
COPY tools /src/tools
COPY configs /src/configs
COPY scripts/container_entrypoint.sh /src/scripts/
ARG CGNP_BUILD_TYPE=RelWithDebInfo
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=${CGNP_BUILD_TYPE} -DBUILD_TESTING=OFF >/dev/null \
 && cmake --build /build -j "$(nproc)" --target cgnp-coordinator cgnp-worker \
 && DESTDIR=/install cmake --install /build --prefix /usr --strip

FROM ${CGNP_BASE}
COPY scripts/packages.txt /tmp/cgnp/scripts/packages.txt
COPY scripts/lib/setup.sh /tmp/cgnp/scripts/lib/setup.sh
RUN bash -c 'source /tmp/cgnp/scripts/lib/setup.sh && cgnp_ensure_packages runtime' \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /tmp/cgnp \
 && echo 'cgnp:x:10001:10001:cgnp:/home/cgnp:/usr/sbin/nologin' >>/etc/passwd \
 && echo 'cgnp:x:10001:' >>/etc/group \
 && mkdir -p /home/cgnp /runs && chown 10001:10001 /home/cgnp /runs
COPY --from=build /install/usr/ /usr/
# The commit, for information only (.dockerignore drops .git, and the build fingerprint is
# made of the sources, flags and toolchain): --build-arg CGNP_GIT_COMMIT=...; here, after the
# build, so that a new commit of the same sources reuses every layer above.
# The RUN makes the layers below depend on its value: podman 4.3 (buildah) reuses a cached
# LABEL or ENV of an ARG whose value changed.
ARG CGNP_GIT_COMMIT=""
RUN printf '%s\n' "$CGNP_GIT_COMMIT" >/usr/share/cgnp/commit
LABEL org.opencontainers.image.revision=$CGNP_GIT_COMMIT
ENV CGNP_GIT_COMMIT=$CGNP_GIT_COMMIT
USER 10001:10001
WORKDIR /home/cgnp
# Alive: PID 1 is one of the two programs and neither a zombie nor stopped (the entry
# point's `health`; it starts no DDS participant).
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 CMD ["/usr/bin/cgnp-entrypoint", "health"]
ENTRYPOINT ["/usr/bin/cgnp-entrypoint"]
CMD ["worker"]
