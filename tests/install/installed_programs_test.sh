#!/usr/bin/env bash
# `cmake --install` into a fresh prefix, then the installed programs run from there as a user runs them:
# every program answers --version, the installed dacrt-render renders the built-in scene to an EXR that an
# independent reader (OpenImageIO's iinfo) opens with the right size and metadata, and the installed dacrt-server
# starts, answers GET /healthz and stops on SIGTERM.
# Usage: installed_programs_test.sh CMAKE BUILD_DIR VERSION PROGRAM...
set -euo pipefail
cmake_command=$1 build_dir=$2 version=$3
shift 3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT

"$cmake_command" --install "$build_dir" --prefix "$prefix" > "$prefix/install.log"
for program in "$@"; do
  installed="$prefix/bin/$program"
  [[ -x $installed ]] || { echo "FAIL: $program is not installed in $prefix/bin"; cat "$prefix/install.log"; exit 1; }
  if [[ $program != dacrt-bench ]]; then  # dacrt-bench has no --version; its --help must still work
    [[ $("$installed" --version) == "$program $version" ]] || { echo "FAIL: $program --version"; exit 1; }
  else
    "$installed" --help > /dev/null || { echo "FAIL: dacrt-bench --help"; exit 1; }
  fi
done

# Run from another folder, so that nothing of the build tree is found by accident.
cd "$prefix"
"$prefix/bin/dacrt-render" --width 16 --height 8 --spp 1 --bounces 1 --threads 1 --out "$prefix/installed.exr" \
  > render.log 2>&1 || { echo "FAIL: the installed dacrt-render failed"; cat render.log; exit 1; }
[[ -s $prefix/installed.exr ]] || { echo "FAIL: no EXR written"; exit 1; }
# The OpenEXR magic number, then what an independent reader says about the file.
[[ $(head -c 4 "$prefix/installed.exr" | od -An -tx1 | tr -d ' \n') == 762f3101 ]] || {
  echo "FAIL: installed.exr does not start with the OpenEXR magic number"; exit 1; }
info=$(iinfo -v "$prefix/installed.exr")
echo "$info" | grep -Eq "16 x +8, 4 channel, float openexr" || { echo "FAIL: iinfo says: $info"; exit 1; }
echo "$info" | grep -q "dacrt/method: \"ours\"" || { echo "FAIL: no dacrt/method metadata: $info"; exit 1; }

"$prefix/bin/dacrt-server" --data-dir "$prefix/data" --listen 127.0.0.1:0 --grpc-listen 127.0.0.1:0 \
  > server.out 2> server.err &
server=$!
for _ in $(seq 100); do
  grep -q "listening" server.out && break
  kill -0 $server 2> /dev/null || { echo "FAIL: the installed dacrt-server exited"; cat server.err; exit 1; }
  sleep 0.1
done
address=$(sed -n 's/.*listening http=\([^ ]*\) .*/\1/p' server.out)
[[ -n $address ]] || { kill $server; echo "FAIL: no listening line"; cat server.out server.err; exit 1; }
health=$(curl -s "http://$address/healthz") || true
kill -TERM $server
wait $server || { echo "FAIL: dacrt-server did not stop cleanly on SIGTERM"; cat server.err; exit 1; }
[[ $health == *'"status":"ok"'* ]] || { echo "FAIL: GET /healthz said: $health"; exit 1; }
echo "installed $* to $prefix/bin; dacrt-render wrote a valid 16x8 EXR, dacrt-server answered /healthz"
