#!/usr/bin/env bash
# Installs the Debian packages magsph needs to build, test and plot. Idempotent: packages that
# are already present are skipped, and nothing is done when everything is installed.
#   scripts/install-deps.sh            build, test and plot
#   scripts/install-deps.sh --compare  also MPI and the Debian source tools for compare_lammps.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libtomlplusplus-dev libcli11-dev libfmt-dev libspdlog-dev libeigen3-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-h5py
)
# --compare: also what scripts/compare_lammps.sh needs to build and run LAMMPS (not CI).
if [ "${1:-}" = "--compare" ]; then
  packages+=(openmpi-bin libopenmpi-dev xz-utils)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq || true
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
