#!/usr/bin/env bash
# Installs the build and test dependencies from Debian 12 packages (nothing is downloaded at
# configure time). Skips apt entirely when everything is already installed.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libcli11-dev libyaml-cpp-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-dev
  clang libclang-rt-14-dev
  gnuplot-nox hyperfine man-db
  gettext gettext-base
  octave octave-control python3-numpy  # the export tests run the Octave and Python scripts
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "Installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
