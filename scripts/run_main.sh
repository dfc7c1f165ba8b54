#!/usr/bin/env bash
# The README's main job: installs what is missing and builds; renders the default scene (the built-in Cornell box)
# with ours and with afra and prints both times; then traces the built-in procedural scenes with every method and
# prints the comparison table (dacrt-bench; arguments given to this script go to dacrt-bench instead of its
# defaults). Images and statistics land in out/main-job/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# The Python client and the `dacrt` command in .venv/ (.venv/bin/dacrt; README, "The Python client").
bash scripts/lib/python_venv.sh -e './client/python[test,ray]'

out=out/main-job
mkdir -p "$out"
declare -A total_ms
for method in ours afra; do
  ./build/cli/dacrt-render --width 512 --height 512 --spp 16 --bounces 4 --method "$method" --seed 1 \
    --out "$out/cornell_$method.exr" --preview "$out/cornell_$method.png" --stats "$out/cornell_$method.json"
  # The report's only "total_ms" is totals.total_ms (the whole render() call).
  total_ms[$method]=$(sed -n 's/^ *"total_ms": \([0-9.e+-]*\),\{0,1\}$/\1/p' "$out/cornell_$method.json" | head -n 1)
done
awk -v ours="${total_ms[ours]}" -v afra="${total_ms[afra]}" 'BEGIN {
  printf "\nCornell box, 512x512, 16 spp, 4 bounces: ours %.0f ms, afra %.0f ms (afra/ours %.2f)\n\n",
         ours, afra, afra / ours }'

if [ $# -eq 0 ]; then
  set -- --sizes 512,1024 --spp 4 --kinds primary,secondary,diffuse --methods afra,ours,embree --threads 1
fi
./build/bench/dacrt-bench "$@"
