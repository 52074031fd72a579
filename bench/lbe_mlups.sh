#!/usr/bin/env bash
# MLUPS of fix lbe_d3q19 on a periodic N^3 box on 1 and 2 ranks, with the triad bandwidth
# measured in the same run and the resulting fraction of the roofline.  One 2-rank job: rank 0
# also times the box alone, alternating with the 2-rank runs, and prints the 2-rank efficiency.
#   bench/lbe_mlups.sh [N=128] [steps=20] [processor grid="* * *"]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mpi=(mpiexec --oversubscribe); [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
"${mpi[@]}" -np 2 "$root/build/lbe_bench" "${1:-128}" "${2:-20}" "${3:-* * *}"
. "$root/bench/machine.sh"; print_machine "$(dirname "${LMP:-$root/build/lmp_mca}")"
