#!/usr/bin/env bash
# Installs the shared libraries dacrt-server and dacrt-render need at run time (no compilers, no headers): the
# runtime stage of docker/Dockerfile. tests/server/runtime_dependencies_test.sh checks this list against what
# the built binaries actually link. Needs root (or sudo).
set -euo pipefail

packages=(
  libembree3-3 libtbb12 libopenimageio2.4 libtinygltf2d libssl3
  libgrpc++1.51 libgrpc29 libprotobuf32 libcpp-httplib0.11
  ca-certificates curl
)

if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "runtime dependencies: all ${#packages[@]} packages present"
  exit 0
fi
echo "runtime dependencies: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
