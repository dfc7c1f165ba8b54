#!/usr/bin/env bash
# Installs what is missing, then configures and builds the project in build/ (Release): everything, or only the
# targets given as arguments (docker/Dockerfile builds dacrt-server and dacrt-render).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
targets=()
[ $# -eq 0 ] || targets=(--target "$@")
cmake --build build --parallel "$(nproc)" "${targets[@]}"
