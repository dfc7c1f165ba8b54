#!/usr/bin/env bash
# Installs the shared libraries dacrt-server and dacrt-render need at run time (no compilers, no headers): the
# runtime stage of docker/Dockerfile. tests/server/runtime_dependencies_test.sh checks this list against what
# the built binaries actually load. `--list` prints the packages. Needs root (or sudo).
set -euo pipefail
source "$(dirname "$0")/lib/install_missing_packages.sh"

packages=(
  libembree3-3 libtbb12 libopenimageio2.4 libtinygltf2d libssl3
  libgrpc++1.51 libgrpc29 libprotobuf32 libcpp-httplib0.11 libarchive13
  ca-certificates curl
)
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
install_missing_packages "runtime dependencies" "${packages[@]}"
