#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds with, only those missing. Needs root (or sudo). Node.js and
# npm build the browser viewer (viewer/); Chromium runs its tests (client/python/tests/test_viewer.py).
set -euo pipefail
source "$(dirname "$0")/lib/install_missing_packages.sh"

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libtbb-dev libtinygltf-dev nlohmann-json3-dev libgtest-dev
  libopenimageio-dev openimageio-tools libssl-dev
  libcli11-dev libcpp-httplib-dev libarchive-dev libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  curl
  python3 python3-venv python3-dev
  nodejs chromium
)
# npm: Debian's package, unless a nodejs from elsewhere (NodeSource's ships npm in it) already gives the command;
# the two conflict.
command -v npm > /dev/null || packages+=(npm)
install_missing_packages dependencies "${packages[@]}"
