#!/usr/bin/env bash
# Time per atom-step of pair_style mca vs gran/hooke/history (same binary, same atoms), on 1 and
# 2 MPI ranks; prints a table for the README (machine: from /proc/cpuinfo).
#   bench/pair_cost.sh [cells=20 -> 32000 automata] [steps=200] [rounds=3]
# Every configuration runs `rounds` times, the configurations alternating, and the fastest run
# of each counts (a shared VM's speed changes between runs by up to 1.5 x: the ratios are taken
# between runs in the same state as far as alternation allows).  Then pair mca on 1 rank at
# maxbond 16, 32 and 64 (atom_style mca's row length), alternating, fastest of `rounds`: the cost
# must not depend on how long the rows are allocated.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lmp="${LMP:-$root/build/lmp_mca}"
n=${1:-20}; steps=${2:-200}; rounds=${3:-3}
mpi=(mpiexec --oversubscribe); [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
declare -A t pair atoms mem
for ((r = 0; r < rounds; r++)); do
  for np in 1 2; do
    for style in mca gran; do
      out=$("${mpi[@]}" -np $np "$lmp" -in "$root/bench/in.pair_cost" -var n "$n" \
            -var steps "$steps" -var style $style -log none)
      loop=$(grep "^Loop time" <<<"$out" | tail -n 1)
      total=$(awk '{print $4}' <<<"$loop")
      if [ -z "${t[$np,$style]:-}" ] || awk -v a="$total" -v b="${t[$np,$style]}" 'BEGIN{exit !(a < b)}'; then
        t[$np,$style]=$total
        pair[$np,$style]=$(grep "^Pair  " <<<"$out" | tail -n 1 | awk -F'|' '{print $3}' | tr -d ' ')
        atoms[$np,$style]=$(awk '{print $NF}' <<<"$(sed 's/ atoms$//' <<<"$loop")")
        mem[$np,$style]=$(grep "Per MPI rank memory" <<<"$out" | tail -n 1 | awk '{print $(NF-1)}')
      fi
    done
  done
done
for np in 1 2; do
  for style in mca gran; do
    total=${t[$np,$style]}; a=${atoms[$np,$style]}
    us=$(awk -v T="$total" -v a="$a" -v s="$steps" -v p="$np" 'BEGIN{printf "%.3f", T*p/(a*s)*1e6}')
    rate=$(awk -v T="$total" -v a="$a" -v s="$steps" 'BEGIN{printf "%.2f", a*s/T/1e6}')
    bytes=$(awk -v m="${mem[$np,$style]}" -v a="$a" -v p="$np" 'BEGIN{printf "%.0f", m*1048576*p/a}')
    printf '%-5s np=%d atoms=%s: loop %.3f s (pair %s s), %s us per atom-step per rank, %s M atom-steps/s, %s B/atom (fastest of %d)\n' \
      $style $np "$a" "$total" "${pair[$np,$style]}" "$us" "$rate" "$bytes" "$rounds"
  done
done
awk -v a="${t[1,mca]}" -v b="${t[1,gran]}" 'BEGIN{printf "ratio mca/gran on 1 rank: %.2f\n", a/b}'
awk -v a="${t[2,mca]}" -v b="${t[2,gran]}" 'BEGIN{printf "ratio mca/gran on 2 ranks: %.2f\n", a/b}'
awk -v a="${t[1,mca]}" -v b="${t[2,mca]}" 'BEGIN{printf "parallel efficiency of mca on 2 ranks: %.0f %%\n", 100*a/(2*b)}'
awk -v a="${t[1,gran]}" -v b="${t[2,gran]}" 'BEGIN{printf "parallel efficiency of gran on 2 ranks: %.0f %%\n", 100*a/(2*b)}'
declare -A best
for ((r = 0; r < rounds; r++)); do
  for mb in 16 32 64; do
    out=$("$lmp" -in "$root/bench/in.pair_cost" -var n "$n" -var steps "$steps" -var style mca \
          -var maxbond $mb -log none)
    total=$(grep "^Loop time" <<<"$out" | tail -n 1 | awk '{print $4}')
    best[$mb]=$(awk -v a="${best[$mb]:-1e30}" -v b="$total" 'BEGIN{print (b < a) ? b : a}')
  done
done
awk -v a="${best[16]}" -v b="${best[32]}" -v c="${best[64]}" 'BEGIN{
  printf "mca on 1 rank, maxbond 16 / 32 / 64: %.3f / %.3f / %.3f s (fastest of %d); 64 vs 16: %+.1f %%\n",
         a, b, c, '"$rounds"', 100 * (c / a - 1)}'
. "$root/bench/machine.sh"; print_machine "$(dirname "${LMP:-$root/build/lmp_mca}")"
