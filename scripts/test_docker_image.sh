#!/usr/bin/env bash
# Builds docker/Dockerfile for real and starts the image's runtime stage, where no Docker engine or registry is
# at hand (a Debian 12 machine, as root): podman builds the image on base images made locally with debootstrap,
# and since `podman run` needs cgroups that such a VM may lack, the runtime stage is mounted (podman create,
# podman mount) and its ENTRYPOINT started there in a chroot, as the image's non-root user, with the image's environment and
# working folder, in a network namespace of its own (so its ports 8080 and 50051 are free). Then: GET /healthz,
# the image's HEALTHCHECK command run as written, `dacrt-render --help`, a gRPC health check, an upload, a job
# rendered to image.exr (checked to be an EXR) and preview.png, and a graceful SIGTERM. That proves the runtime
# stage holds every library and file the two programs need, which tests/server/runtime_dependencies_test.sh
# only infers from the package lists.
#
# Installs podman, debootstrap and jq with apt-get when missing. The base images localhost/debian:12 and
# localhost/debian:12-slim (one debootstrap --variant=minbase bookworm root file system, from the Debian mirror
# that this machine's apt sources name) are made once and kept: the root file system's tarball in the cache folder
# ($DACRT_DOCKER_CACHE, default ~/.cache/dacrt-docker), the images in podman's storage. podman caches the build's
# layers too, so a run with unchanged sources skips the compile.
#
# Usage: scripts/test_docker_image.sh [--refresh-base] [--no-cache] [--no-build]
#   --refresh-base  make the base images again (a new debootstrap)
#   --no-cache      build every layer of docker/Dockerfile again (podman build --no-cache)
#   --no-build      check the image built before ($DACRT_IMAGE) without building it
# Environment: DACRT_IMAGE (default localhost/dacrt-server:latest), DACRT_DOCKER_CACHE, DACRT_DEBIAN_MIRROR
# (default: the mirror of this machine's apt sources).
set -euo pipefail
cd "$(dirname "$0")/.."

refresh_base=0
no_cache=()
build=1
for arg in "$@"; do
  case $arg in
    --refresh-base) refresh_base=1 ;;
    --no-cache) no_cache=(--no-cache) ;;
    --no-build) build=0 ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "unknown argument: $arg (see --help)" >&2; exit 2 ;;
  esac
done
[ "$(id -u)" -eq 0 ] || { echo "FAIL: run as root (podman build of base images, chroot, mounts)" >&2; exit 1; }

cache=${DACRT_DOCKER_CACHE:-$HOME/.cache/dacrt-docker}
image=${DACRT_IMAGE:-localhost/dacrt-server:latest}
base_tarball=$cache/debian-12-minbase.tar
mkdir -p "$cache"

step="start"
started=$SECONDS
step_started=$SECONDS
step() {
  [ "$step" = start ] || echo "== $step: $((SECONDS - step_started)) s (total $((SECONDS - started)) s)" >&2
  step=$1
  step_started=$SECONDS
  echo "== $step" >&2
}
fail() {
  echo "FAIL [$step]: $*" >&2
  exit 1
}
trap 'echo "FAIL [$step]: line $LINENO: \"$BASH_COMMAND\" exited with status $?" >&2' ERR

# Everything this run mounts, starts or creates, undone on any exit.
work=""
container=""
server_pid=""
mounts=() # what this run mounted in the container's file system, in order
mounted_under() { # the mount points under $1, deepest first
  awk -v p="$1/" 'index($2 "/", p) == 1 {print $2}' /proc/self/mounts | sort -r
}
unmount_under() {
  local m
  for m in $(mounted_under "$1"); do umount "$m" 2>/dev/null || umount -l "$m" || true; done
}
remove_tree() { # never rm -rf a tree that still has something mounted in it
  [ -n "$1" ] && [ -d "$1" ] || return 0
  unmount_under "$1"
  if [ -n "$(mounted_under "$1")" ]; then
    echo "WARNING: $1 still has mounts; left in place" >&2
  else
    rm -rf "$1"
  fi
}
# Whether process $1 runs (kill -0 also succeeds on a child that exited and is not reaped yet).
alive() { [ -r "/proc/$1/status" ] && ! grep -q '^State:[[:space:]]*Z' "/proc/$1/status" 2>/dev/null; }
cleanup() {
  local rc=$?
  trap - ERR
  if [ -n "$server_pid" ] && alive "$server_pid"; then
    kill -TERM "$server_pid" 2>/dev/null || true
    for _ in $(seq 1 100); do alive "$server_pid" || break; sleep 0.1; done
    kill -KILL "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount "${mounts[i]}" 2>/dev/null || umount -l "${mounts[i]}" || echo "WARNING: cannot unmount ${mounts[i]}" >&2
  done
  # -v: the anonymous volume create made for VOLUME /data. (podman rm says it cannot reach systemd to remove the
  # HEALTHCHECK's timer, which create never made.)
  if [ -n "$container" ]; then
    podman umount "$container" > /dev/null 2>&1 || true
    podman rm -f -v "$container" > /dev/null 2>&1 || echo "WARNING: podman rm -f -v $container failed" >&2
  fi
  remove_tree "$work"
  if [ "$rc" -eq 0 ]; then echo "PASS: $image checked in $((SECONDS - started)) s" >&2; fi
  exit "$rc"
}
trap cleanup EXIT

# ---------------------------------------------------------------------------------------------------------------
step "tools (podman, debootstrap, jq)"
missing=()
for tool in podman:podman debootstrap:debootstrap jq:jq curl:curl unshare:util-linux nsenter:util-linux ip:iproute2; do
  command -v "${tool%%:*}" > /dev/null || missing+=("${tool#*:}")
done
if [ ${#missing[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi
podman --version

# ---------------------------------------------------------------------------------------------------------------
step "base images localhost/debian:12 and :12-slim"
# apt's own sources name the mirror: the first URI of a "deb" entry (one-line or deb822) whose suite is $1.
apt_uri_for_suite() {
  local suite=$1 f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v s="$suite" '$1 == "deb" { i = 2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
                                     if ($(i + 1) == s) { print $i; exit } }' "$f"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v s="$suite" 'BEGIN { RS = ""; FS = "\n" }
      { types = uris = suites = ""; enabled = 1
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^Types:/) types = " " substr($i, 7) " "
          if ($i ~ /^URIs:/) { uris = substr($i, 6); sub(/^ +/, "", uris); split(uris, u, " "); uris = u[1] }
          if ($i ~ /^Suites:/) suites = " " substr($i, 8) " "
          if ($i ~ /^Enabled: *no/) enabled = 0
        }
        if (enabled && types ~ / deb / && index(suites, " " s " ") && uris != "") { print uris; exit } }' "$f"
  done
}
if [ "$refresh_base" = 1 ]; then
  podman rmi -f localhost/debian:12-slim localhost/debian:12 > /dev/null 2>&1 || true
  rm -f "$base_tarball"
fi
if [ "$build" = 0 ]; then
  echo "skipped (--no-build)"
elif podman image exists localhost/debian:12 && podman image exists localhost/debian:12-slim; then
  echo "cached: $(podman image inspect --format '{{.Id}} {{.Created}}' localhost/debian:12 | cut -c1-12,65-)"
else
  if [ ! -s "$base_tarball" ]; then
    mirror=${DACRT_DEBIAN_MIRROR:-$(apt_uri_for_suite bookworm | head -n 1)}
    [ -n "$mirror" ] || fail "no Debian bookworm mirror in /etc/apt/sources.list(.d); set DACRT_DEBIAN_MIRROR"
    security=$(apt_uri_for_suite bookworm-security | head -n 1)
    echo "debootstrap from $mirror${security:+ (security: $security)}"
    work=$(mktemp -d "$cache/rootfs.XXXXXX")
    debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" > "$cache/debootstrap.log" 2>&1 ||
      { tail -n 20 "$cache/debootstrap.log" >&2; fail "debootstrap failed (log: $cache/debootstrap.log)"; }
    # The sources of Debian's own debian:12 image (deb822, with updates and security), from this mirror.
    rm -f "$work/rootfs/etc/apt/sources.list"
    {
      printf 'Types: deb\nURIs: %s\nSuites: bookworm bookworm-updates\nComponents: main\n' "$mirror"
      printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
      if [ -n "$security" ]; then
        printf '\nTypes: deb\nURIs: %s\nSuites: bookworm-security\nComponents: main\n' "$security"
        printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
      fi
    } > "$work/rootfs/etc/apt/sources.list.d/debian.sources"
    rm -rf "$work/rootfs/var/lib/apt/lists/"* "$work/rootfs/var/cache/apt/archives/"*.deb
    : > "$work/rootfs/etc/resolv.conf"
    echo "dacrt-build" > "$work/rootfs/etc/hostname"
    unmount_under "$work/rootfs"
    tar --numeric-owner -C "$work/rootfs" -cf "$base_tarball.partial" .
    mv "$base_tarball.partial" "$base_tarball"
    remove_tree "$work"
    work=""
  fi
  podman import --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    --change 'CMD ["bash"]' "$base_tarball" localhost/debian:12 > /dev/null
  podman tag localhost/debian:12 localhost/debian:12-slim
  echo "imported $base_tarball ($(du -h "$base_tarball" | cut -f1)) as localhost/debian:12 and :12-slim"
fi

# podman build with --isolation=chroot binds this machine's /dev read-only into every RUN step. Where /dev/null is
# not the character device (a regular file left by some tool), each "> /dev/null" in a RUN step fails with
# "Read-only file system" (apt-key does one, so apt-get update fails). Then podman builds in a mount namespace of
# its own in which a real null device is bound over /dev/null; this machine's /dev is not changed.
podman_build() {
  if [ -c /dev/null ]; then
    podman build "$@"
    return
  fi
  echo "note: /dev/null is not a character device here; podman builds with a real one bound over it" >&2
  rm -f "$cache/null"
  mknod -m 666 "$cache/null" c 1 3
  unshare --mount --propagation private -- /bin/sh -c 'mount --bind "$0" /dev/null && exec podman build "$@"' \
    "$cache/null" "$@"
}

# ---------------------------------------------------------------------------------------------------------------
step "build context (.dockerignore)"
if [ "$build" = 1 ]; then
# What COPY . . really receives: the context as podman sends it, after .dockerignore.
context_report=$(printf '%s\n' 'FROM localhost/debian:12-slim' 'COPY . /context' \
  'RUN echo CONTEXT-BEGIN && du -sk /context | cut -f1 && ls -A /context && echo CONTEXT-END' |
  podman_build --isolation=chroot --pull=never --layers=false --rm -t localhost/dacrt-context-check -f - . 2>&1) ||
  { echo "$context_report" >&2; fail "podman build of the context check failed"; }
podman rmi -f localhost/dacrt-context-check > /dev/null 2>&1 || true
context_listing=$(echo "$context_report" | sed -n '/^CONTEXT-BEGIN$/,/^CONTEXT-END$/p' | sed -e '1d' -e '$d')
context_kib=$(echo "$context_listing" | head -n 1)
[[ $context_kib =~ ^[0-9]+$ ]] || fail "no context size in: $context_report"
context_files=$(echo "$context_listing" | tail -n +2 | tr '\n' ' ')
echo "context: $((context_kib / 1024)) MiB: $context_files"
for unwanted in build out .git .venv; do
  case " $context_files " in *" $unwanted "*) fail "$unwanted/ is in the build context: add it to .dockerignore" ;; esac
done
case " $context_files " in *" build-"*) fail "a build-*/ folder is in the build context: add it to .dockerignore" ;; esac
[ "$context_kib" -lt 65536 ] || fail "the build context is $((context_kib / 1024)) MiB (over 64 MiB): what is not excluded?"
else
  echo "skipped (--no-build)"
fi

# ---------------------------------------------------------------------------------------------------------------
step "podman build -f docker/Dockerfile (both stages)"
# Where this machine reaches the npm registry and PyPI through a TLS-inspecting proxy (its CA bundle named by
# NODE_EXTRA_CA_CERTS, PIP_CERT or SSL_CERT_FILE), the build's npm and pip get the same bundle, mounted for the
# build only (docker/Dockerfile's ARGs).
ca_args=()
ca_bundle=${NODE_EXTRA_CA_CERTS:-${PIP_CERT:-${SSL_CERT_FILE:-}}}
if [ -n "$ca_bundle" ] && [ -f "$ca_bundle" ]; then
  echo "note: npm and pip in the build use this machine's CA bundle $ca_bundle"
  ca_args=(--volume "$ca_bundle:/run/build-ca.crt:ro" --build-arg NODE_EXTRA_CA_CERTS=/run/build-ca.crt
           --build-arg PIP_CERT=/run/build-ca.crt)
fi
# --format docker: an OCI image would drop HEALTHCHECK. --pull=never: the FROM images are the local ones.
# The full log goes to $cache/build.log; the steps and errors to the terminal.
if [ "$build" = 0 ]; then
  echo "skipped (--no-build)"
elif ! podman_build --isolation=chroot --ulimit nofile=1024:4096 --format docker --pull=never "${no_cache[@]}" \
  "${ca_args[@]}" -f docker/Dockerfile -t "$image" . 2>&1 | tee "$cache/build.log" |
  { grep -E '(^|\] )STEP|^--> Using cache|^COMMIT|^Error' || true; }; then
  tail -n 40 "$cache/build.log" >&2
  fail "podman build failed (log: $cache/build.log)"
fi
podman image exists "$image" || fail "no image $image after the build"
echo "image $image: $(podman image inspect --format '{{.Id}}' "$image" | cut -c1-12), $(podman image inspect --format '{{.Size}}' "$image" | awk '{printf "%.0f MB", $1 / 1e6}')"

# ---------------------------------------------------------------------------------------------------------------
step "mount the runtime stage's files (podman create, podman mount)"
config=$(podman image inspect --format '{{json .Config}}' "$image")
healthcheck=$(podman image inspect --format '{{json .HealthCheck}}' "$image")
mapfile -t entrypoint < <(echo "$config" | jq -r '((.Entrypoint // []) + (.Cmd // []))[]')
mapfile -t environment < <(echo "$config" | jq -r '(.Env // [])[]')
user=$(echo "$config" | jq -r '.User // ""')
workdir=$(echo "$config" | jq -r '.WorkingDir // ""')
[ ${#entrypoint[@]} -gt 0 ] || fail "the image has no ENTRYPOINT or CMD"
[ -n "$user" ] || fail "the image runs as root (no USER)"
echo "entrypoint: ${entrypoint[*]}; user: $user; workdir: ${workdir:-/}; env: ${environment[*]}"

work=$(mktemp -d "${TMPDIR:-/tmp}/dacrt-image-test.XXXXXX")
# The container's file system as podman mounts it (the image's layers plus an empty upper layer that takes what
# the test writes; podman rm drops it): no copy of the image's 1 GB.
container=$(podman create "$image")
root=$(podman mount "$container")
[ -x "$root/usr/local/bin/dacrt-server" ] || fail "no /usr/local/bin/dacrt-server in the image"
passwd_entry=$(awk -F: -v u="$user" '$1 == u || $3 == u' "$root/etc/passwd" | head -n 1)
[ -n "$passwd_entry" ] || fail "user $user is not in the image's /etc/passwd"
uid=$(echo "$passwd_entry" | cut -d: -f3)
gid=$(echo "$passwd_entry" | cut -d: -f4)
home=$(echo "$passwd_entry" | cut -d: -f6)
[ "$uid" != 0 ] && [ "$gid" != 0 ] || fail "user $user is root ($passwd_entry)"
echo "container $(echo "$container" | cut -c1-12) mounted at $root; user $user is $uid:$gid, home $home"

# The kernel file systems a container gets: /proc, a private /dev with the usual nodes, /dev/shm.
mount -t proc proc "$root/proc"
mounts+=("$root/proc")
mount -t tmpfs -o mode=755,nosuid,size=1m dev "$root/dev"
mounts+=("$root/dev")
for node in null:1:3 zero:1:5 full:1:7 random:1:8 urandom:1:9 tty:5:0; do
  IFS=: read -r name major minor <<< "$node"
  mknod -m 666 "$root/dev/$name" c "$major" "$minor"
done
ln -s /proc/self/fd "$root/dev/fd"
ln -s /proc/self/fd/0 "$root/dev/stdin"
ln -s /proc/self/fd/1 "$root/dev/stdout"
ln -s /proc/self/fd/2 "$root/dev/stderr"
mkdir "$root/dev/shm"
mount -t tmpfs -o mode=1777,nosuid,nodev,size=64m shm "$root/dev/shm"
mounts+=("$root/dev/shm")

# in_image [--net] COMMAND...: runs COMMAND in the chroot as the image's user, with only the image's environment,
# in the image's working folder; --net joins the server's network namespace.
in_image() {
  local net=()
  if [ "$1" = "--net" ]; then net=(nsenter "--net=/proc/$server_pid/ns/net"); shift; fi
  "${net[@]}" env -i "${environment[@]}" HOME="$home" HOSTNAME=dacrt-image-test \
    /usr/sbin/chroot --userspec="$uid:$gid" --groups="$gid" "$root" /bin/sh -c 'cd "$0" && exec "$@"' "${workdir:-/}" "$@"
}
# on_server COMMAND...: a command of this machine (curl) in the server's network namespace.
on_server() { nsenter "--net=/proc/$server_pid/ns/net" "$@"; }

# ---------------------------------------------------------------------------------------------------------------
step "dacrt-render --help in the image"
in_image dacrt-render --help > "$work/render-help.txt" 2>&1 || { cat "$work/render-help.txt" >&2; fail "dacrt-render --help failed"; }
grep -q -- '--spp' "$work/render-help.txt" || { cat "$work/render-help.txt" >&2; fail "dacrt-render --help printed no --spp"; }
echo "dacrt-render --help: $(wc -l < "$work/render-help.txt") lines"

step "dacrt-merge, the dacrt command and Ray in the image (a KubeRay head or worker: docker/kubernetes/)"
in_image dacrt-merge --help > "$work/merge-help.txt" 2>&1 || { cat "$work/merge-help.txt" >&2; fail "dacrt-merge --help failed"; }
in_image dacrt render --help > "$work/dacrt-help.txt" 2>&1 || { cat "$work/dacrt-help.txt" >&2; fail "dacrt render --help failed"; }
grep -q -- '--ray' "$work/dacrt-help.txt" || { cat "$work/dacrt-help.txt" >&2; fail "dacrt render --help printed no --ray"; }
in_image python3 -c 'import ray, dacrt.distributed; print("ray", ray.__version__)' || fail "ray or dacrt.distributed does not import"
in_image wget --version > /dev/null || fail "no wget (KubeRay's probes run it)"

# ---------------------------------------------------------------------------------------------------------------
step "start the ENTRYPOINT as $user"
# A network namespace of its own, loopback up: the ENTRYPOINT's 0.0.0.0:8080 and :50051 are free whatever runs here.
unshare --net -- /bin/sh -c 'ip link set lo up && exec "$@"' sh \
  env -i "${environment[@]}" HOME="$home" HOSTNAME=dacrt-image-test \
  /usr/sbin/chroot --userspec="$uid:$gid" --groups="$gid" "$root" /bin/sh -c 'cd "$0" && exec "$@"' "${workdir:-/}" \
  "${entrypoint[@]}" > "$work/server.out" 2>&1 &
server_pid=$!
for _ in $(seq 1 300); do # up to 30 s: a guard against a server that never listens
  grep -q "listening http=" "$work/server.out" && break
  alive "$server_pid" || { cat "$work/server.out" >&2; fail "dacrt-server exited at start"; }
  sleep 0.1
done
grep -q "listening http=" "$work/server.out" || { cat "$work/server.out" >&2; fail "no listening line in 30 s"; }
grep "listening http=" "$work/server.out"
read -r _ real_uid _ < <(grep '^Uid:' "/proc/$server_pid/status")
[ "$real_uid" = "$uid" ] || fail "the server runs as uid $real_uid, not $uid"
grep -q '^Uid:[[:space:]]*'"$uid"'[[:space:]]*'"$uid"'[[:space:]]*'"$uid"'[[:space:]]*'"$uid"'$' "/proc/$server_pid/status" ||
  fail "the server has a uid other than $uid: $(grep '^Uid:' "/proc/$server_pid/status")"
exe=$(readlink "/proc/$server_pid/exe")
[ "$exe" = "$root/usr/local/bin/dacrt-server" ] || fail "the server process runs $exe, not the image's dacrt-server"
echo "pid $server_pid runs $exe as uid $real_uid"

# ---------------------------------------------------------------------------------------------------------------
step "GET /healthz and the image's HEALTHCHECK"
code=$(on_server curl -s -o "$work/healthz.json" -w '%{http_code}' http://127.0.0.1:8080/healthz) || true
[ "$code" = 200 ] || fail "GET /healthz answered ${code:-nothing}: $(cat "$work/healthz.json" 2>/dev/null)"
echo "GET /healthz: $code $(cat "$work/healthz.json")"
[ "$healthcheck" != null ] && [ -n "$healthcheck" ] || fail "the image has no HEALTHCHECK (built as OCI, not --format docker?)"
mapfile -t health_test < <(echo "$healthcheck" | jq -r '.Test[]')
case ${health_test[0]} in
  CMD-SHELL) health_command=(/bin/sh -c "${health_test[1]}") ;;
  CMD) health_command=("${health_test[@]:1}") ;;
  *) fail "HEALTHCHECK of an unknown form: $healthcheck" ;;
esac
in_image --net "${health_command[@]}" > "$work/health.out" 2>&1 ||
  { cat "$work/health.out" >&2; fail "the HEALTHCHECK command (${health_test[*]:1}) failed in the image"; }
echo "HEALTHCHECK (${health_test[*]:1}): $(cat "$work/health.out")"

# ---------------------------------------------------------------------------------------------------------------
step "gRPC health check on :50051"
# grpc.health.v1.Health/Check with an empty HealthCheckRequest (a 5-byte gRPC frame), over HTTP/2 without TLS.
printf '\0\0\0\0\0' | on_server curl -s --http2-prior-knowledge -o "$work/grpc.bin" -D "$work/grpc.headers" \
  -H 'content-type: application/grpc' -H 'te: trailers' --data-binary @- \
  http://127.0.0.1:50051/grpc.health.v1.Health/Check || fail "no answer on the gRPC port"
# SERVING is status 1: the frame is 0, length 2, field 1 = 1 (08 01).
[ "$(od -An -tx1 "$work/grpc.bin" | tr -d ' \n')" = 00000000020801 ] ||
  fail "gRPC health answered $(od -An -tx1 "$work/grpc.bin"), not SERVING; headers: $(cat "$work/grpc.headers")"
echo "gRPC health: SERVING"

# ---------------------------------------------------------------------------------------------------------------
step "upload a scene (POST /v1/scenes)"
# A unit quad facing +z as a .glb (one mesh, positions and indices in the binary chunk).
python3 - "$work/quad.glb" << 'EOF'
import json, struct, sys
positions = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)  # 60 bytes in all: chunks stay 4-byte aligned
binary = positions + indices
gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.2, 1]}}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [-1, -1, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
text = json.dumps(gltf).encode()
text += b" " * (-len(text) % 4)
body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
with open(sys.argv[1], "wb") as f:
    f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
EOF
code=$(on_server curl -s -o "$work/scene.json" -w '%{http_code}' -X POST 'http://127.0.0.1:8080/v1/scenes?name=quad.glb' \
  -H 'Content-Type: model/gltf-binary' --data-binary @"$work/quad.glb") || true
[ "$code" = 201 ] || fail "POST /v1/scenes answered ${code:-nothing}: $(cat "$work/scene.json" 2>/dev/null)"
scene=$(jq -r '.id' "$work/scene.json")
echo "scene $scene: $(jq -c '{name, triangles}' "$work/scene.json")"

# ---------------------------------------------------------------------------------------------------------------
step "render a job (POST /v1/jobs, 32x32, 2 spp)"
code=$(on_server curl -s -o "$work/job.json" -w '%{http_code}' -X POST http://127.0.0.1:8080/v1/jobs \
  -H 'Content-Type: application/json' \
  -d "{\"sceneId\": \"$scene\", \"width\": 32, \"height\": 32, \"spp\": 2, \"bounces\": 2,
       \"environment\": {\"radiance\": {\"x\": 1, \"y\": 1, \"z\": 1}}}") || true
[ "$code" = 202 ] || fail "POST /v1/jobs answered ${code:-nothing}: $(cat "$work/job.json" 2>/dev/null)"
job=$(jq -r '.id' "$work/job.json")
state=""
for _ in $(seq 1 1200); do # up to 120 s: a guard against a job that never ends
  on_server curl -sf -o "$work/job.json" "http://127.0.0.1:8080/v1/jobs/$job" || fail "GET /v1/jobs/$job failed"
  state=$(jq -r '.state' "$work/job.json")
  case $state in JOB_STATE_SUCCEEDED | JOB_STATE_FAILED | JOB_STATE_CANCELLED) break ;; esac
  sleep 0.1
done
[ "$state" = JOB_STATE_SUCCEEDED ] || fail "job $job ended $state: $(cat "$work/job.json")"
echo "job $job: $state"
on_server curl -sf -o "$work/image.exr" "http://127.0.0.1:8080/v1/jobs/$job/image.exr" || fail "GET image.exr failed"
[ "$(head -c 4 "$work/image.exr" | od -An -tx1 | tr -d ' \n')" = 762f3101 ] || fail "image.exr is not an OpenEXR file"
on_server curl -sf -o "$work/preview.png" "http://127.0.0.1:8080/v1/jobs/$job/preview.png" || fail "GET preview.png failed"
[ "$(head -c 8 "$work/preview.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "preview.png is not a PNG"
on_server curl -sf "http://127.0.0.1:8080/v1/jobs/$job/stats.json" | jq -e . > /dev/null || fail "stats.json is not JSON"
echo "image.exr $(stat -c %s "$work/image.exr") bytes (OpenEXR), preview.png $(stat -c %s "$work/preview.png") bytes (PNG), stats.json"
[ -f "$root/data/jobs/$job/image.exr" ] || fail "the job's files are not in the image's /data"
[ "$(stat -c %u "$root/data/jobs/$job/image.exr")" = "$uid" ] || fail "the job's files are not owned by $user"

# ---------------------------------------------------------------------------------------------------------------
step "stop with SIGTERM (as docker stop does)"
kill -TERM "$server_pid"
status=0
for _ in $(seq 1 300); do alive "$server_pid" || break; sleep 0.1; done
alive "$server_pid" && fail "dacrt-server still runs 30 s after SIGTERM"
wait "$server_pid" || status=$?
server_pid=""
[ "$status" = 0 ] || { cat "$work/server.out" >&2; fail "dacrt-server exited with status $status after SIGTERM"; }
echo "dacrt-server stopped, status 0"
step "done"
