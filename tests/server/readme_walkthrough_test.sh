#!/usr/bin/env bash
# Runs the README's service walk-through (the sh block between "walkthrough: begin" and "walkthrough: end")
# against a real dacrt-server on a free port, as a user would type it from the repository root, then checks what
# it left: both EXRs, statistics and previews, the SSE stream ending in SUCCEEDED, and afra's image equal to
# ours (the two methods give the same hits, so the same pixels). Skips (77) without ../shared/scenes/bunny.glb.
# Usage: readme_walkthrough_test.sh SERVER_EXE SOURCE_DIR SHARED_DIR
set -euo pipefail
server_exe=$1 source_dir=$2 shared_dir=$3
if [ ! -f "$shared_dir/scenes/bunny.glb" ]; then
  echo "skipped: $shared_dir/scenes/bunny.glb is absent (the walk-through uploads it)"
  exit 77
fi

work=$(mktemp -d)
server_pid=""
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
# The block's relative paths: the current folder is a repository root with ../shared beside it.
mkdir -p "$work/repo"
ln -s "$(cd "$shared_dir" && pwd)" "$work/shared"

"$server_exe" --listen 127.0.0.1:0 --grpc-listen 127.0.0.1:0 --data-dir "$work/data" > "$work/server.out" 2>&1 &
server_pid=$!
for _ in $(seq 1 600); do  # up to 60 s: a guard against a server that never listens, not a measure
  grep -q "listening http=" "$work/server.out" && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.out"; exit 1; }
  sleep 0.1
done
address=$(sed -n 's/^dacrt-server: listening http=\([^ ]*\) .*/\1/p' "$work/server.out")
[ -n "$address" ] || { echo "FAIL: no listening line"; cat "$work/server.out"; exit 1; }

sed -n '/<!-- walkthrough: begin -->/,/<!-- walkthrough: end -->/p' "$source_dir/README.md" |
  sed -e '1,/^```sh$/d' -e '/^```$/,$d' > "$work/walkthrough.sh"
grep -q '^DACRT=http://127.0.0.1:8080$' "$work/walkthrough.sh" || { echo "FAIL: the block lost its DACRT= line"; exit 1; }
sed -i "s|^DACRT=http://127.0.0.1:8080$|DACRT=http://$address|" "$work/walkthrough.sh"

(cd "$work/repo" && bash -euo pipefail "$work/walkthrough.sh") > "$work/walkthrough.out" 2>&1 || {
  echo "FAIL: the walk-through failed:"; cat "$work/walkthrough.out"; tail -20 "$work/server.out"; exit 1; }
cat "$work/walkthrough.out"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
[ "$(grep -c '"state":"JOB_STATE_SUCCEEDED","progress"' "$work/walkthrough.out")" -eq 2 ] ||
  fail "both event streams end in SUCCEEDED"
grep -q '"phase":"trace"' "$work/walkthrough.out" || fail "the event streams show the trace phase"
for method in ours afra; do
  exr="$work/repo/bunny_$method.exr"
  [ "$(head -c 4 "$exr" | od -An -tx1 | tr -d ' ')" = "762f3101" ] || fail "bunny_$method.exr is an OpenEXR file"
  grep -q "\"method\": \"$method\"" "$work/repo/bunny_$method.json" || fail "bunny_$method.json names $method"
  grep -q '"triangles": 69630' "$work/repo/bunny_$method.json" || fail "bunny_$method.json is the bunny's"
  [ "$(head -c 8 "$work/repo/bunny_$method.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] ||
    fail "bunny_$method.png is a PNG"
done
idiff -fail 0 -warn 0 "$work/repo/bunny_ours.exr" "$work/repo/bunny_afra.exr" > "$work/idiff.out" 2>&1 ||
  { cat "$work/idiff.out"; fail "afra's image equals ours pixel for pixel"; }
[ "$failures" -eq 0 ] || exit 1
echo "the README walk-through works: both methods' EXR, statistics and preview downloaded, images identical"
