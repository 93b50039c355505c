#!/usr/bin/env bash
# Build LAMMPS with its SPH package from Debian's source package, for the side-by-side
# benchmark (bench/peers/README.md). Not part of the build or the tests.
#
#   bench/peers/build_lammps.sh            # -> $ARMANDO_PEERS/lammps/build/lmp
#
# ARMANDO_PEERS (default ~/.cache/armando-peers) holds the source and the build, outside
# the tree. Needs root for apt-get (it adds a deb-src entry for the mirror the machine's
# deb lines name, then installs cmake, g++, dpkg-dev and libopenmpi-dev). JOBS (default 2)
# sets the build's parallelism; the build runs under nice.
set -euo pipefail

peers=${ARMANDO_PEERS:-$HOME/.cache/armando-peers}
jobs=${JOBS:-2}
mkdir -p "$peers"

if [[ -x $peers/lammps/build/lmp ]]; then
  echo "LAMMPS already built: $peers/lammps/build/lmp"
  exit 0
fi

# Debian images ship only binary lines: add the matching source lines once.
src_list=/etc/apt/sources.list.d/armando-peers-src.sources
if ! apt-get source --print-uris lammps >/dev/null 2>&1; then
  main=/etc/apt/sources.list.d/debian.sources
  [[ -f $main ]] || { echo "no $main to copy a mirror from; add a deb-src line by hand" >&2; exit 1; }
  sed 's/^Types: deb$/Types: deb-src/' "$main" >"$src_list"
  apt-get update -qq
fi
apt-get install -y -qq cmake g++ make dpkg-dev libopenmpi-dev openmpi-bin >/dev/null

cd "$peers"
if ! compgen -G "lammps-*/cmake/CMakeLists.txt" >/dev/null; then
  apt-get source --download-only lammps
  dpkg-source --no-check -x lammps_*.dsc >/dev/null
fi
srcdir=$(ls -d "$peers"/lammps-*/ | head -1)
ln -sfn "$srcdir" "$peers/lammps"

# Only the SPH package; MPI from Debian; no FFT, JPEG, PNG or Python, so the build stays
# small (~20 min on 2 shared cores).
cmake -S "$peers/lammps/cmake" -B "$peers/lammps/build" -DCMAKE_BUILD_TYPE=Release \
  -DBUILD_MPI=on -DBUILD_OMP=on -DPKG_SPH=on -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off \
  -DWITH_GZIP=off -DBUILD_SHARED_LIBS=off -DCMAKE_CXX_FLAGS="-O3 -march=native" \
  >"$peers/cmake.log"
nice -n 10 cmake --build "$peers/lammps/build" -j"$jobs" >"$peers/build.log"
echo "built $peers/lammps/build/lmp"
