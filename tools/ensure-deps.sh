#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: installs the Debian packages the build and the tests need.
# As root it runs apt-get itself; otherwise it prints the exact command.
set -uo pipefail
packages=(
  build-essential autoconf automake libtool pkg-config
  libhdf5-dev libgsl-dev libyaml-cpp-dev libcli11-dev libgtest-dev
  hdf5-tools python3 python3-h5py python3-numpy python3-matplotlib curl
  python3-dev python3-pybind11 pybind11-dev python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "ensure-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq "${missing[@]}" >/dev/null ||
    { echo "ensure-deps: apt-get install failed" >&2; exit 1; }
else
  echo "ensure-deps: missing Debian packages; install them with:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
