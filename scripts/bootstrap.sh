#!/usr/bin/env bash
# Installs everything sinterbed needs on a fresh Debian bookworm machine.
# Idempotent: it prints nothing and does nothing when all is already present.
#   1. Debian packages (OpenFOAM v1912 runtime, LAMMPS, Eigen, HDF5, GoogleTest, ...).
#   2. OpenFOAM v1912 headers from Debian's own source package, unpacked once
#      into .cache/openfoam-src (git-ignored), with lnInclude folders made.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${SINTERBED_CACHE:-$ROOT/.cache}"
SUDO=""
[ "$(id -u)" = 0 ] || SUDO="sudo"

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  openfoam libopenfoam openmpi-bin libopenmpi-dev
  libeigen3-dev libhdf5-dev hdf5-tools
  lammps
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev libfmt-dev libcgal-dev nlohmann-json3-dev
  python3-numpy python3-matplotlib python3-h5py python3-pytest
  dpkg-dev universal-ctags
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

apt_updated=0
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  $SUDO apt-get update -qq
  apt_updated=1
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

OF_SRC="$CACHE/openfoam-src"
if [ ! -f "$OF_SRC/.complete" ]; then
  echo "bootstrap: fetching OpenFOAM v1912 headers (Debian source package)"
  # A deb-src entry derived from this machine's own Debian sources.
  SRCLIST=/etc/apt/sources.list.d/sinterbed-deb-src.sources
  if [ ! -f "$SRCLIST" ]; then
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then
      sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | $SUDO tee "$SRCLIST" >/dev/null
    elif [ -f /etc/apt/sources.list ]; then
      grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' | $SUDO tee /etc/apt/sources.list.d/sinterbed-deb-src.list >/dev/null
    else
      echo "bootstrap: no Debian apt sources found to derive a deb-src entry from" >&2; exit 1
    fi
    apt_updated=0
  fi
  [ $apt_updated = 1 ] || $SUDO apt-get update -qq
  rm -rf "$CACHE/openfoam-dl" && mkdir -p "$CACHE/openfoam-dl"
  (cd "$CACHE/openfoam-dl" && apt-get source -qq --download-only openfoam >/dev/null 2>&1 || apt-get source -qq --download-only openfoam)
  (cd "$CACHE/openfoam-dl" && dpkg-source --no-check -x ./*.dsc src >/dev/null)
  rm -rf "$OF_SRC" && mv "$CACHE/openfoam-dl/src" "$OF_SRC" && rm -rf "$CACHE/openfoam-dl"
  for lib in src/OpenFOAM src/OSspecific/POSIX src/finiteVolume src/meshTools; do
    (cd "$OF_SRC/$lib" && WM_PROJECT_DIR="$OF_SRC" bash "$OF_SRC/wmake/wmakeLnInclude" -u . >/dev/null 2>&1)
  done
  touch "$OF_SRC/.complete"
fi
