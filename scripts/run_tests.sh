#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test through ctest; then runs the
# tracer-level engine suites again with the kernels an AVX2 machine and an SSE-only machine use, forced on this
# CPU through DACRT_MAX_ISA (engine/simd/cpu_isa.h), so that every machine checks the paths other users take.
# Then the viewer's unit tests (node --test). Last, in .venv/: the Python client (client/python: ruff, mypy
# --strict and pytest against the built binaries, the viewer in Chromium included),
# and the HTTP API fuzzed against proto/openapi.yaml by schemathesis (tests/api_fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600

# Exact equality with brute force, robustness, watertightness, thread and ISA determinism, Embree agreement and
# the renderer's determinism: the suites whose answers pass through the kernels' and Embree's ISA.
forced='DacrtVsNaive|DacrtVsEmbree|Robust|Watertight|Scales|Threads|Occlusion|Mechanism|RendererDeterminism'
caps=(sse2)
grep -q avx512f /proc/cpuinfo && caps=(avx2 sse2)  # on an AVX2 machine, avx2 is what the run above used
for cap in "${caps[@]}"; do
  echo "== the same suites with DACRT_MAX_ISA=$cap (kernels and Embree limited to $cap) =="
  DACRT_MAX_ISA=$cap ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600 -L engine \
    -R "$forced"
done

# The browser viewer's own tests (viewer/test: the data shaping and the charts, node's test runner; the build
# above ran `npm ci` and bundled it into dacrt-server). Its tests in Chromium are among the pytest tests below.
echo "== viewer: tsc, node --test =="
(cd viewer && npx --no-install tsc --noEmit -p . && npm test --silent)

# The Python client and `dacrt` command (client/python): set up .venv/ (scripts/lib/python_venv.sh; the ray extra for
# the dacrt.distributed tests), then ruff, mypy --strict on the package and pytest against the dacrt-server,
# dacrt-render and dacrt-merge built above.
echo "== client/python: ruff, mypy --strict, pytest =="
bash scripts/lib/python_venv.sh -e './client/python[test,ray]' -r scripts/requirements-api-fuzz.txt \
  -r scripts/requirements-kubernetes.txt
.venv/bin/ruff check --config client/python/pyproject.toml client/python
.venv/bin/mypy --strict --config-file client/python/pyproject.toml client/python/src/dacrt
DACRT_SERVER_EXE="$PWD/build/server/dacrt-server" DACRT_RENDER_EXE="$PWD/build/cli/dacrt-render" \
  .venv/bin/python -m pytest -q -p no:cacheprovider client/python/tests

# The HTTP API against its OpenAPI document: schemathesis, every check, with and without a token; any finding
# but the deliberate refusals in tests/api_fuzz/deliberate_refusals.py fails.
bash tests/api_fuzz/fuzz_http_api.sh build
