#!/usr/bin/env bash
# Installs the Debian 12 packages morphcheck builds and tests with, and only
# those that are missing, so running it again is quick and changes nothing.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config
  libboost-graph-dev libz3-dev libgtest-dev libgmock-dev libfmt-dev libbox2d-dev
  libcli11-dev nlohmann-json3-dev libbenchmark-dev libxxhash-dev nettle-dev spin
  chromium libxml2-dev libpng-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
