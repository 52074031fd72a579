#!/usr/bin/env bash
# Cost split (pair mca, fluid step, coupling) per MD step of a saturated bonded specimen of
# 4 n^3 automata (default n = 18: 23,328 automata, 12 bonds each) in fix lbe_d3q19, on 1 and 2
# ranks: the LAMMPS timer's Pair line and the fix's own split printed after the run.
#   bench/coupling_cost.sh [mode=drag] [n=18] [cells=13] [steps=200]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lmp="${LMP:-$root/build/lmp_mca}"
mpi=(mpiexec --oversubscribe); [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
mode=${1:-drag}; n=${2:-18}; cells=${3:-13}; steps=${4:-200}
printf "%-5s %-6s %9s %7s %10s %10s %10s %10s\n" ranks mode automata nodes "pair[ms]" \
  "fluid[ms]" "coupl[ms]" "coupl/fluid"
for np in 1 2; do
  out=$("${mpi[@]}" -np "$np" "$lmp" -in "$root/bench/in.coupling_cost" -log none -var mode "$mode" \
    -var n "$n" -var cells "$cells" -var steps "$steps")
  atoms=$(echo "$out" | sed -n 's/^Loop time of .* with \([0-9]*\) atoms$/\1/p' | tail -n 1)
  pair=$(echo "$out" | awk '/^Pair  *\|/ {print $5}' | tail -n 1)
  split=$(echo "$out" | grep "fix lbe_d3q19: .* fluid steps" | tail -n 1)
  fluid=$(echo "$split" | sed 's/.*fluid \([0-9.e+-]*\) s.*/\1/')
  coupling=$(echo "$split" | sed 's/.*coupling \([0-9.e+-]*\) s.*/\1/')
  awk -v np="$np" -v mode="$mode" -v a="$atoms" -v c="$cells" -v s="$steps" -v p="$pair" \
    -v f="$fluid" -v k="$coupling" 'BEGIN { printf "%-5d %-6s %9d %7d %10.3f %10.3f %10.3f %10.2f\n",
      np, mode, a, c * c * c, 1000 * p / s, 1000 * f / s, 1000 * k / s, k / f }'
done
echo "(per MD step; the fluid steps every 2 MD steps)"
. "$root/bench/machine.sh"; print_machine "$(dirname "${LMP:-$root/build/lmp_mca}")"
