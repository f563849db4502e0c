#!/usr/bin/env bash
# Installs the Debian packages capict builds against, only when some are missing.
# Idempotent: when everything is present it only runs dpkg-query (well under a second).
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang clang-tidy
  libembree-dev libtbb-dev libopenexr-dev libeigen3-dev libcli11-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpugixml-dev
  groff-base man-db
  python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
