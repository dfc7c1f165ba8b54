#!/usr/bin/env bash
# Regenerates the README's measured tables (the seed paper's protocol, issue 9): builds, then runs dacrt-bench
# on the seed's Sibenik, Sponza and Conference, the bunny (from ../shared/scenes when present) and the procedural
# hall, atrium and terrain at 512^2, 1024^2 and 2048^2 x 4 spp, primary / mirror-secondary / diffuse rays, afra
# and ours, one thread, warm (median of --repeat 3 after a cold call); then the ablation at 1024^2, ours against
# Embree on the bunny, and scripts/seed_table.py, which writes the tables and the chart into README.md.
#   SIZES=512,1024 REPEAT=3 SCENES="hall atrium" bash scripts/seed_table.sh   (a shorter run)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null

if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import matplotlib" 2>/dev/null; then
  python3 -m venv .venv
  .venv/bin/pip install --quiet -r scripts/requirements-bench.txt
fi

out=out/seed-table
mkdir -p "$out" docs/images
sizes=${SIZES:-512,1024,2048}
repeat=${REPEAT:-3}
shared=../shared/scenes
scene_args=()
if [ -n "${SCENES:-}" ]; then
  for s in $SCENES; do scene_args+=(--scene "$s"); done
else
  for s in sibenik sponza conference bunny; do
    if [ -f "$shared/$s.glb" ]; then scene_args+=(--scene "$shared/$s.glb"); else echo "seed_table.sh: $shared/$s.glb absent, skipped" >&2; fi
  done
  scene_args+=(--scene hall --scene atrium --scene terrain)
fi
bench=./build/bench/dacrt-bench
common=(--spp 4 --threads 1 --repeat "$repeat")
main_cmd=("$bench" "${scene_args[@]}" --sizes "$sizes" --kinds primary,secondary,diffuse --methods afra,ours "${common[@]}")
ablation_cmd=("$bench" "${scene_args[@]}" --sizes 1024 --kinds primary,secondary,diffuse --methods afra,ours --ablation --improvements-ablation "${common[@]}")
bunny=$shared/bunny.glb
[ -f "$bunny" ] || bunny=hall
big_cmd=("$bench" --scene "$shared/sibenik.glb" --sizes 4096 --kinds primary --methods afra,ours --spp 4 --threads 1 --repeat 1)
embree_cmd=("$bench" --scene "$bunny" --sizes 2048 --spp 1 --kinds primary,diffuse --methods ours,embree --threads 1 --repeat "$repeat")
threads_cmd=("$bench" --scene "$bunny" --sizes 2048 --spp 1 --kinds primary,diffuse --methods ours,embree --threads 2 --repeat "$repeat")

"${main_cmd[@]}" --json "$out/main.json" | tee "$out/main.txt"
"${ablation_cmd[@]}" --json "$out/ablation.json" | tee "$out/ablation.txt"
"${embree_cmd[@]}" --json "$out/embree.json" | tee "$out/embree.txt"
"${threads_cmd[@]}" --json "$out/embree-2-threads.json" | tee "$out/embree-2-threads.txt"
main_jsons=("$out/main.json")
commands=(--command "${main_cmd[*]}")
if [ -z "${SCENES:-}" ] && [ -f "$shared/sibenik.glb" ] && [ -z "${NO_4096:-}" ]; then
  # 4096^2 x 4 spp (67M rays, 5.4 GB in flight) on the seed's Sibenik primary rays only: the seed's largest size.
  "${big_cmd[@]}" --json "$out/sibenik-4096.json" | tee "$out/sibenik-4096.txt"
  main_jsons+=("$out/sibenik-4096.json")
  commands+=(--command "${big_cmd[*]}")
fi

.venv/bin/python scripts/seed_table.py "${main_jsons[@]}" --ablation "$out/ablation.json" --embree "$out/embree.json" "$out/embree-2-threads.json" \
  --chart docs/images/seed-speedup.png --chart-link docs/images/seed-speedup.png --readme README.md \
  "${commands[@]}" --command "${ablation_cmd[*]}" --command "${embree_cmd[*]}" --command "${threads_cmd[*]}" >/dev/null
echo "seed_table.sh: README.md and docs/images/seed-speedup.png updated from $out/"
