#!/usr/bin/env bash
# The Docker image's runtime stage installs only scripts/install_runtime_dependencies.sh's packages. No Docker
# engine runs in CI, so this checks the same thing without one: every shared library the built binaries load
# (ldd) belongs to a package that those packages pull in (their Depends, recursively), so the image's binaries
# will start.
# Usage: runtime_dependencies_test.sh SOURCE_DIR BINARY...
set -euo pipefail
source_dir=$1
shift

# Every installed package's dependencies, read once (one dpkg-query per package would take a minute).
declare -A depends_of=()
while IFS=$'\t' read -r package depends; do
  depends_of[$package]=$depends
done < <(dpkg-query -W -f='${Package}\t${Depends}, ${Pre-Depends}\n')

declare -A closure=()
queue=($(bash "$source_dir/scripts/install_runtime_dependencies.sh" --list))
# Essential packages are in every Debian image (libc6, libgcc-s1, libstdc++6 through them, ...).
queue+=($(dpkg-query -W -f='${Package} ${Essential}\n' | awk '$2 == "yes" {print $1}'))
queue+=(libc6 libgcc-s1 libstdc++6)
while [ ${#queue[@]} -gt 0 ]; do
  p=${queue[-1]}
  unset 'queue[-1]'
  p=${p%%:*}
  [ -n "$p" ] && [ -z "${closure[$p]:-}" ] || continue
  closure[$p]=1
  # "a (>= 1), b | c, d:any" -> a b c d
  for d in $(echo "${depends_of[$p]:-}" | tr ',|' '\n\n' | sed -e 's/(.*)//' -e 's/:any//' -e 's/ //g'); do
    [ -z "${closure[$d]:-}" ] && queue+=("$d")
  done
done

failures=0
# Who owns each library: one dpkg -S over every path as ldd gives it and as it resolves, with and without /usr
# (Debian 12 merges /lib into /usr/lib, dpkg records either).
declare -A libraries=()
for binary in "$@"; do
  [ -x "$binary" ] || { echo "FAIL: $binary is not built"; failures=$((failures + 1)); continue; }
  if ldd "$binary" | grep -q "not found"; then
    echo "FAIL: $binary has unresolved libraries:"; ldd "$binary" | grep "not found"; failures=$((failures + 1))
  fi
  for lib in $(ldd "$binary" | awk '/=>/ {print $3}'); do libraries[$lib]="${libraries[$lib]:-} $(basename "$binary")"; done
  echo "$(basename "$binary"): $(ldd "$binary" | grep -c '=>') libraries"
done
candidates=()
for lib in "${!libraries[@]}"; do
  real=$(readlink -f "$lib")
  candidates+=("$lib" "$real" "${lib#/usr}" "/usr$lib" "${real#/usr}" "/usr$real")
done
declare -A owner_of=()
while IFS= read -r line; do
  owner_of[${line#*: }]=${line%%:*}
done < <(dpkg -S "${candidates[@]}" 2>/dev/null | grep -v '^diversion')
for lib in "${!libraries[@]}"; do
  real=$(readlink -f "$lib")
  owner=""
  for candidate in "$lib" "$real" "${lib#/usr}" "/usr$lib" "${real#/usr}" "/usr$real"; do
    owner=${owner_of[$candidate]:-}
    [ -n "$owner" ] && break
  done
  if [ -z "$owner" ]; then
    echo "FAIL:${libraries[$lib]} loads $lib, which no Debian package owns"; failures=$((failures + 1))
  elif [ -z "${closure[$owner]:-}" ]; then
    echo "FAIL:${libraries[$lib]} loads $lib from package $owner, which the runtime packages do not pull in"
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ] || { echo "$failures problem(s): add the packages to scripts/install_runtime_dependencies.sh"; exit 1; }
echo "every library comes from the runtime packages (${#closure[@]} packages in their closure)"
