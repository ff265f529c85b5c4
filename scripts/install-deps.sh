#!/usr/bin/env bash
# Install the Debian 12 packages graindrag needs (only what is missing). Run as root.
set -euo pipefail
packages=(build-essential cmake git libfmt-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
          libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
          python3-numpy python3-matplotlib python3-scipy libopenmpi-dev openmpi-bin time)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
