# A container image of argusd and argus on Debian 12, for those who deploy with containers:
#   docker build -f deploy/Dockerfile -t argus .
#   docker run --network host -v argus-state:/var/lib/argus argus            # the daemon
#   docker run --rm --network host argus argus subscribe --domain 0          # the CLI
# DDS discovers peers by multicast on the host's interfaces: run with --network host (or give
# Cyclone a profile with unicast peers: -e CYCLONEDDS_URI=file:///etc/argus/cyclonedds.xml
# -v ./my-cyclonedds.xml:/etc/argus/cyclonedds.xml). Logs go to stderr (`docker logs`).
# The build stage installs what building needs with deploy/install-deps.sh --build; the image
# carries only the run-time libraries. (Not built in CI: its machines have no Docker.)

FROM debian:12 AS build
COPY deploy/install-deps.sh /src/deploy/install-deps.sh
RUN /src/deploy/install-deps.sh --build && rm -rf /var/lib/apt/lists/*
COPY . /src
WORKDIR /src
RUN cmake --preset release && cmake --build --preset release --target argusd argus \
    && cmake --install build/release --prefix /opt/argus

FROM debian:12-slim
# The shared libraries argusd and argus link (ldd, mapped to packages with dpkg -S).
RUN apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
      --no-install-recommends libddsc0debian liberfa1 libceres3 libgoogle-glog0v6 libfmt9 \
      libspdlog1.10 libpqxx-6.4 libsqlite3-0 libyaml-cpp0.7 libprometheus-cpp-core1.0 \
      libsystemd0 libcpp-httplib0.11 libtinyxml2-9 \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /opt/argus/bin/argusd /opt/argus/bin/argus /usr/local/bin/
COPY deploy/argusd.example.yaml /etc/argus/argusd.yaml
# A relative store URL (the default sqlite://argus.db) lands in the volume, owned by the
# unprivileged user the daemon runs as.
RUN mkdir -p /var/lib/argus && chown 65532:65532 /var/lib/argus
WORKDIR /var/lib/argus
VOLUME /var/lib/argus
USER 65532:65532
# HTTP (/healthz, /readyz, /metrics, /v1/...) on the host's loopback with --network host.
CMD ["argusd", "--config", "/etc/argus/argusd.yaml", "--http", "127.0.0.1:8089"]
