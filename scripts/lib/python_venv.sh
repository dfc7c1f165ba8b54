#!/usr/bin/env bash
# Creates (once) the project's Python virtual environment .venv/ with Debian's python3 (3.11 on Debian 12, from
# the python3-venv package that scripts/install_dependencies.sh installs) and pip-installs into it what the
# arguments name, only when they changed since the last run:
#   bash scripts/lib/python_venv.sh -e './client/python[test]' -r scripts/requirements-X.txt ...
# Every argument goes to `pip install` as it is (requirement files, editable installs, package specs), so other
# parts of the project can add their own requirements to the same .venv. Prints the venv's python at the end.
set -euo pipefail
cd "$(dirname "$0")/../.."

venv=.venv
python=/usr/bin/python3
[ -x "$python" ] || python=python3
if [ ! -x "$venv/bin/python" ]; then
  echo "python venv: creating $venv with $("$python" --version)"
  "$python" -m venv "$venv"
fi

if [ $# -gt 0 ]; then
  # Install again only when the arguments, or a file they name (a requirements file, a pyproject.toml), changed.
  stamp="$venv/.installed-$(printf '%s\n' "$@" | sha256sum | cut -c1-16)"
  digest=$(
    printf '%s\n' "$@"
    for arg in "$@"; do
      path=${arg%%\[*}
      [ -f "$path" ] && sha256sum "$path"
      [ -f "$path/pyproject.toml" ] && sha256sum "$path/pyproject.toml"
    done
    true
  )
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$digest" ]; then
    echo "python venv: pip install $*"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "$@"
    printf '%s' "$digest" > "$stamp"
  else
    echo "python venv: $* already installed"
  fi
fi
echo "$venv/bin/python"
