#!/usr/bin/env bash
# Installs what is missing, builds, and starts dacrt-server in the foreground: HTTP on 127.0.0.1:8080, gRPC on
# 127.0.0.1:50051, data in out/server-data (scenes and jobs survive restarts). Arguments go to dacrt-server and
# override these defaults (e.g. --listen 0.0.0.0:8080 --token secret). The built-in Cornell box (scene id
# "cornell") is always there, so a first `curl` needs no upload. Stop with Ctrl-C.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out/server-data
exec ./build/server/dacrt-server --listen 127.0.0.1:8080 --grpc-listen 127.0.0.1:50051 --data-dir out/server-data "$@"
