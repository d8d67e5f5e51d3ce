#!/usr/bin/env bash
# Installs every system package that building and testing swarmsim needs, then
# the Python virtual environment .venv/ with the swarmsim package
# (bindings/python, editable) and its test dependencies from PyPI.
# Idempotent: packages already present are skipped; apt-get runs only when
# something is missing, pip only when the Python requirements, the package's
# build files or the .lcm types changed (stamp .venv/.swarmsim-deps).
# Uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libode-dev libeigen3-dev libgeographiclib-dev libopencv-dev libapriltag-dev
  liblcm-dev liblcm-bin libglib2.0-dev
  libsundials-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libboost-dev libgtest-dev libgmock-dev iproute2 util-linux libxml2-utils
  libosmium2-dev libexpat1-dev zlib1g-dev libbz2-dev libgdal-dev gdal-bin
  clang-format clang-tidy
  clang-14 libclang-rt-14-dev libomp-14-dev
  python3 python3-venv python3-dev pybind11-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#packages[@]} system packages present"
else
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  echo "setup-deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Python: .venv/ with the swarmsim package. The stamp holds a hash of everything the
# install depends on; when it matches, nothing is done.
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="$root/.venv"
py_pkg="$root/bindings/python"
python="${SWARMSIM_BOOTSTRAP_PYTHON:-python3}"
key="$( { "$python" --version 2>&1; cat "$py_pkg/requirements-dev.txt" "$py_pkg/pyproject.toml" \
          "$py_pkg/setup.py" "$root"/interface/lcmtypes/*.lcm; } | sha256sum | cut -d' ' -f1)"
stamp="$venv/.swarmsim-deps"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$key" ] && [ -x "$venv/bin/python" ] &&
   "$venv/bin/python" -c 'import swarmsim.lcmtypes' 2>/dev/null; then
  echo "setup-deps: Python venv .venv up to date"
  exit 0
fi
echo "setup-deps: installing the Python venv in .venv"
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$py_pkg/requirements-dev.txt"
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e "$py_pkg"
echo "$key" > "$stamp"
