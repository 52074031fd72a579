#!/usr/bin/env bash
# Configure and build lammps-mca against the installed LAMMPS (after scripts/setup.sh).
#   scripts/build.sh              -> build/        (launcher: build/lmp_mca)
#   scripts/build.sh --sanitize   -> build-asan/   (AddressSanitizer + UBSan)
#   scripts/build.sh --lammps2025 -> build-2025/   (against LAMMPS 4 Feb 2025 built from Debian
#                                     13's source by scripts/build-lammps-2025.sh, cached)
# Extra arguments are passed to cmake's configure step (e.g. -D LAMMPS_SOURCE_DIR=...).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir="$root/build"; opts=(-D CMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  # -O2 -g: sanitizers stay exact, Eigen and the long physics tests stay fast
  shift; dir="$root/build-asan"; opts=(-D CMAKE_BUILD_TYPE=RelWithDebInfo -D MCA_SANITIZE=ON)
fi
cache="${LAMMPS_MCA_CACHE:-$HOME/.cache/lammps-mca}"
if [ "${1:-}" = "--lammps2025" ]; then
  shift; dir="$root/build-2025"
  prefix=$("$root/scripts/build-lammps-2025.sh" | sed -n 's/^lammps-2025: prefix *//p' | head -n 1)
  # the 2025 library has PKG_PLUGIN: its own lmp hosts the plugin tests
  opts+=(-D "CMAKE_PREFIX_PATH=$prefix" -D "LAMMPS_SOURCE_DIR=$prefix/include/lammps"
    -D "MCA_PLUGIN_HOST_LMP=$prefix/bin/lmp")
else
  host=$(ls "$cache"/build-plugin-host-*/lmp 2>/dev/null | head -n 1 || true)
  [ -n "$host" ] && opts+=(-D "MCA_PLUGIN_HOST_LMP=$host")
fi
cmake -S "$root" -B "$dir" -D MCA_WERROR=ON "${opts[@]}" "$@" >/dev/null
cmake --build "$dir" -j "$(nproc)"
echo "build: launcher at $dir/lmp_mca, plugin at $dir/mcaplugin.so"
