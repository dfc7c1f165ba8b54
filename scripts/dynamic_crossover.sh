#!/usr/bin/env bash
# Regenerates the README's dynamic-scene section (issue 15): builds dacrt-bench, runs the dynamic benchmark on the
# skinned BrainStem figure from ../shared/scenes (afra, ours, embree rebuilding and embree-refit refitting every
# frame; 128^2 to 2048^2 x 1 spp, primary and diffuse rays), then scripts/dynamic_crossover.py, which writes the
# table, the crossovers and docs/images/dynamic_crossover.png into README.md.
#   FRAMES=0-120:24 REPEAT=3 THREADS=2 SIZES=128,256,512,1024,2048 bash scripts/dynamic_crossover.sh
#   PYTHON=/path/to/python-with-matplotlib ...   (else .venv/, made from scripts/requirements-bench.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -n "${NO_BUILD:-}" ] || bash scripts/build.sh dacrt-bench >/dev/null

python=${PYTHON:-.venv/bin/python}
if [ -z "${PYTHON:-}" ] && { [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import matplotlib" 2>/dev/null; }; then
  python3 -m venv .venv
  .venv/bin/pip install --quiet -r scripts/requirements-bench.txt
fi

scene=../shared/scenes/animated/BrainStem/BrainStem.gltf
if [ ! -f "$scene" ]; then
  echo "dynamic_crossover.sh: $scene is absent (../shared/scenes beside the clone); nothing measured" >&2
  exit 1
fi
out=out/dynamic-crossover
mkdir -p "$out" docs/images
cmd=(./build/bench/dacrt-bench --scene "$scene" --frames "${FRAMES:-0-120:24}" --sizes "${SIZES:-128,256,512,1024,2048}"
     --spp 1 --kinds primary,diffuse --methods afra,ours,embree,embree-refit --threads "${THREADS:-2}"
     --repeat "${REPEAT:-3}")
"${cmd[@]}" --json "$out/brainstem.json" | tee "$out/brainstem.txt"
"$python" scripts/dynamic_crossover.py "$out/brainstem.json" --plot docs/images/dynamic_crossover.png \
  --readme README.md --command "${cmd[*]}" >/dev/null
echo "dynamic_crossover.sh: README.md and docs/images/dynamic_crossover.png updated from $out/"
