#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then traces the built-in procedural scenes with every
# method and prints the comparison table (dacrt-bench; pass other dacrt-bench arguments to override).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
if [ $# -eq 0 ]; then
  set -- --sizes 512,1024 --spp 4 --kinds primary,secondary,diffuse --methods afra,ours,embree --threads 1
fi
./build/bench/dacrt-bench "$@"
