#!/usr/bin/env bash
# The HTTP API against its own document: schemathesis (scripts/requirements-api-fuzz.txt, in .venv/) generates
# requests from proto/openapi.yaml (examples, boundary values, random and schema-violating data, and stateful
# sequences that follow the document's links: upload a scene, submit a job of it, watch, cancel, requeue, delete)
# and runs every check (--checks all) on the answers. Twice: on a server without a token (the document less its
# security requirement, which such a server does not have) and on one with a token (sent on every request; the
# auth checks then try without it and with a wrong one). The servers have small limits so that every job the
# fuzzer submits is tiny. Any finding fails, except the deliberate refusals listed, with their reasons, in
# tests/api_fuzz/deliberate_refusals.py.
#   bash tests/api_fuzz/fuzz_http_api.sh [BUILD_DIR]      (default build/; run by scripts/run_tests.sh)
# DACRT_FUZZ_MAX_EXAMPLES (default 25) sets the test cases per operation and phase: 25 is ~2,400 requests in
# ~40 s here; 500 is a long run (before a release). DACRT_FUZZ_SEED (default 20261218) picks other requests.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
server_binary="$build/server/dacrt-server"
schemathesis=.venv/bin/schemathesis
[ -x "$server_binary" ] || { echo "fuzz_http_api: no $server_binary (build first)" >&2; exit 1; }
[ -x "$schemathesis" ] || { echo "fuzz_http_api: no $schemathesis (bash scripts/lib/python_venv.sh -r scripts/requirements-api-fuzz.txt)" >&2; exit 1; }

work=$(mktemp -d)
server_pid=
stop_server() {
  if [ -n "$server_pid" ]; then
    kill "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
    server_pid=
  fi
}
trap 'stop_server; rm -rf "$work"' EXIT
reports="$build/api-fuzz"
mkdir -p "$reports"

# Starts dacrt-server on free ports with a fresh data folder; sets $url.
start_server() {
  local name=$1
  shift
  "$server_binary" --data-dir "$work/$name-data" --listen 127.0.0.1:0 --grpc-listen 127.0.0.1:0 \
    --workers 1 --threads-per-job 1 --max-bounces 2 --max-pixel-samples 262144 --max-upload-mb 1 \
    --max-queued-jobs 8 --keep-finished-jobs 64 "$@" > "$work/$name.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 1 100); do
    if grep -q "listening http=" "$work/$name.log"; then
      url="http://$(sed -n 's/.*listening http=\([^ ]*\).*/\1/p' "$work/$name.log" | head -1)"
      return 0
    fi
    sleep 0.1
  done
  echo "fuzz_http_api: dacrt-server did not start:" >&2
  cat "$work/$name.log" >&2
  return 1
}

# Bounded and repeatable: the same requests on every run (a fixed seed, no example database between runs).
fuzz() {
  local name=$1 document=$2
  shift 2
  echo "== schemathesis: $name =="
  local status=0
  SCHEMATHESIS_HOOKS=deliberate_refusals PYTHONPATH=tests/api_fuzz \
    "$schemathesis" run "$document" --url "$url" --checks all --max-examples "${DACRT_FUZZ_MAX_EXAMPLES:-25}" --seed "${DACRT_FUZZ_SEED:-20261218}" --workers 1 \
    --generation-database none --request-timeout 30 --no-color --warnings off \
    --report junit --report-junit-path "$reports/$name.xml" "$@" > "$work/$name.out" 2>&1 || status=$?
  tail -n 25 "$work/$name.out"
  if [ "$status" -ne 0 ]; then
    echo "fuzz_http_api: findings against $document ($name): the whole output follows; server log: $work/$name.log" >&2
    cat "$work/$name.out" >&2
    echo "--- server log ---" >&2
    tail -n 50 "$work/$name.log" >&2
    return "$status"
  fi
}

# A server without a token has no security requirement: the same document without it.
.venv/bin/python - "$work/openapi-without-token.yaml" <<'PYTHON'
import sys, yaml
with open("proto/openapi.yaml") as f:
    document = yaml.safe_load(f)
document.pop("security", None)
with open(sys.argv[1], "w") as f:
    yaml.safe_dump(document, f, sort_keys=False)
PYTHON

start_server without-token
fuzz without-token "$work/openapi-without-token.yaml"
stop_server

token="fuzz-$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')"
start_server with-token --token "$token"
fuzz with-token proto/openapi.yaml -H "Authorization: Bearer $token"
stop_server
echo "fuzz_http_api: no findings (reports in $reports/)"
