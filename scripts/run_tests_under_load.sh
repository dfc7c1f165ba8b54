#!/usr/bin/env bash
# Proof that no test depends on timing or machine speed: the engine and server suites, each test repeated until it
# fails or has passed REPEAT times (default 10), while stress-ng keeps every core busy with a competing process.
# Installs stress-ng if missing and builds build/ first (scripts/build.sh). Extra arguments go to ctest (e.g.
# -R Cancel to repeat only some tests). Takes about 45 min on 2 cores for the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/install_missing_packages.sh
install_missing_packages "under-load test" stress-ng
bash scripts/build.sh

repeat=${REPEAT:-10}
cores=$(nproc)
# Longer than any run of the suite; the trap ends it as soon as ctest is done.
stress-ng --cpu "$cores" --timeout 4h --quiet &
stress_pid=$!
trap 'kill "$stress_pid" 2>/dev/null || true; wait "$stress_pid" 2>/dev/null || true' EXIT
echo "stress-ng --cpu $cores is running (pid $stress_pid); ctest repeats every test up to $repeat times"
ctest --test-dir build -L 'engine|server' --repeat "until-fail:$repeat" --parallel "$cores" --timeout 900 \
  --output-on-failure "$@"
