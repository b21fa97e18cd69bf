#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need; does nothing if they are present.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev nlohmann-json3-dev
  libcpp-httplib-dev libsqlite3-dev libssl-dev libnlopt-cxx-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev ccache
  python3-dev python3-venv python3-pip python3-setuptools python3-wheel python3-numpy pybind11-dev
  python3-pybind11 python3-pytest python3-matplotlib python3-nbformat python3-nbconvert
  jupyter-nbconvert jupyter-core python3-ipykernel
  libxml2-utils
  libpq-dev postgresql
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
