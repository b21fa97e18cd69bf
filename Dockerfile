# The Hexaglide design service: `hexaglide serve` on 0.0.0.0:8080 as a non-root user.
# It binds a non-loopback address, so it needs an API token and refuses to start without one:
#   docker run -e HEXAGLIDE_API_TOKEN=<at least 16 characters> -p 8080:8080 hexaglide
# (or -e HEXAGLIDE_API_TOKEN_FILE=/run/secrets/<file>, one token a line). See docs/security.md.
# Build here with ../shared/tools/container-check build . TAG (podman), anywhere with docker build.
# The page's plotting library is vendored from npm into web/vendor/ by scripts/vendor-web.sh
# (scripts/build.sh and scripts/container-smoke.sh run it): run that before `docker build`.

FROM debian:bookworm-slim AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake ninja-build pkg-config \
      libeigen3-dev nlohmann-json3-dev libcpp-httplib-dev libsqlite3-dev libssl-dev libnlopt-cxx-dev zlib1g-dev libpq-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY CMakeLists.txt ./
COPY include include
COPY src src
COPY examples examples
COPY web web
RUN ls web/vendor/plotly-cartesian-*.min.js >/dev/null \
 || { echo "web/vendor/plotly-cartesian-*.min.js is missing: run scripts/vendor-web.sh before building the image" >&2; exit 1; }
COPY api api
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DHEXAGLIDE_BUILD_TESTS=OFF -DHEXAGLIDE_BUILD_BENCH=OFF -DCMAKE_INSTALL_PREFIX=/opt/hexaglide \
 && cmake --build build -j2 --target hexaglide \
 && cmake --install build

FROM debian:bookworm-slim
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libcpp-httplib0.11 libsqlite3-0 libssl3 libnlopt-cxx0 zlib1g libpq5 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --user-group --home-dir /var/lib/hexaglide --create-home --shell /usr/sbin/nologin hexaglide
COPY --from=build /opt/hexaglide /opt/hexaglide
USER hexaglide
WORKDIR /var/lib/hexaglide
VOLUME ["/var/lib/hexaglide"]
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 \
  CMD ["/opt/hexaglide/bin/hexaglide", "health", "--port", "8080"]
ENTRYPOINT ["/opt/hexaglide/bin/hexaglide"]
CMD ["serve", "--host", "0.0.0.0", "--port", "8080", "--data-dir", "/var/lib/hexaglide"]
