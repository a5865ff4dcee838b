#!/usr/bin/env bash
# Installs hywave's build and tool dependencies from Debian's archive.
# Idempotent: packages already present are not touched, so a second run is quick.
set -euo pipefail
pkgs=(cmake make g++ pkg-config libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev
      nlohmann-json3-dev zlib1g-dev googletest libgtest-dev libbenchmark-dev
      libopenmpi-dev openmpi-bin python3-numpy python3-matplotlib)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
