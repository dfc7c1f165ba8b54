# dacrt-server in a container. Build from the repository root:
#   docker build -f docker/Dockerfile -t dacrt-server .
#   docker run --rm -p 8080:8080 -p 50051:50051 -v dacrt-data:/data dacrt-server
# (podman: podman build --format docker ..., or the OCI format drops the HEALTHCHECK.)
# The build stage runs the same commands as CI and the README (scripts/build.sh installs the Debian 12 packages
# with scripts/install_dependencies.sh, then builds the three programs; with RUN_TESTS=1 scripts/run_tests.sh
# builds everything and runs the suite); the runtime stage holds only the programs and the shared libraries
# they load (scripts/install_runtime_dependencies.sh, whose list tests/server/runtime_dependencies_test.sh checks
# against the built binaries), and the Python client with Ray in /opt/dacrt (the `dacrt` command, `ray start`),
# so that the same image is a KubeRay head or worker (docker/kubernetes/; KubeRay's probes need wget).
# scripts/test_docker_image.sh builds this image and starts its runtime stage.

FROM debian:12 AS build
ARG RUN_TESTS=0
# Behind a TLS-inspecting proxy, the builder passes its CA bundle (mounted for the build only) to npm and pip,
# e.g. --volume /etc/ssl/certs/ca-certificates.crt:/run/build-ca.crt:ro --build-arg NODE_EXTRA_CA_CERTS=/run/build-ca.crt
# --build-arg PIP_CERT=/run/build-ca.crt (scripts/test_docker_image.sh does so when this machine uses one). Unset
# otherwise; nothing of it stays in the image.
ARG NODE_EXTRA_CA_CERTS
ARG PIP_CERT
WORKDIR /src
COPY . .
RUN rm -rf build build-* \
 && if [ "$RUN_TESTS" = "1" ]; then bash scripts/run_tests.sh; else bash scripts/build.sh dacrt-server dacrt-render dacrt-merge; fi

FROM debian:12-slim AS runtime
ARG PIP_CERT
COPY scripts/install_runtime_dependencies.sh /tmp/scripts/
COPY scripts/lib/ /tmp/scripts/lib/
COPY client/python/ /tmp/client/
RUN bash /tmp/scripts/install_runtime_dependencies.sh \
 && apt-get install -y --no-install-recommends python3 python3-venv wget \
 && python3 -m venv /opt/dacrt && /opt/dacrt/bin/pip install --no-cache-dir '/tmp/client[ray-cluster]' \
 && rm -rf /var/lib/apt/lists/* /tmp/scripts /tmp/client \
 && useradd --system --uid 10001 --user-group --home-dir /data --shell /usr/sbin/nologin dacrt \
 && mkdir -p /data && chown dacrt:dacrt /data
ENV PATH=/opt/dacrt/bin:$PATH
COPY --from=build /src/build/server/dacrt-server /src/build/cli/dacrt-render /src/build/cli/dacrt-merge /usr/local/bin/
USER dacrt
WORKDIR /data
VOLUME ["/data"]
EXPOSE 8080 50051
# The token, when wanted, comes from the environment (DACRT_SERVER_TOKEN), never from the image.
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["dacrt-server", "--listen", "0.0.0.0:8080", "--grpc-listen", "0.0.0.0:50051", "--data-dir", "/data"]
