#!/usr/bin/env bash
# MLUPS of fix lbe_d3q19 on a periodic N^3 box on 1 and 2 ranks, with the triad bandwidth
# measured in the same run and the resulting fraction of the roofline.
#   bench/lbe_mlups.sh [N=128] [steps=20]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mpi=(mpiexec --oversubscribe); [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
for np in 1 2; do "${mpi[@]}" -np $np "$root/build/lbe_bench" "${1:-128}" "${2:-20}"; done
grep -m1 "model name" /proc/cpuinfo | sed 's/.*: /machine: /'
