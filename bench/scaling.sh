#!/usr/bin/env bash
# Strong and weak scaling of pair mca (bench/in.pair_cost: bonded fcc block) and of the fluid
# alone (lbe_bench: periodic box) on 1, 2 and 4 MPI ranks, as one table.
#   strong: the same problem on every rank count (32,000 automata; a 128^3 lattice);
#   weak: the same share per rank (~16,000 automata; ~96^3 nodes per rank).
# Efficiency: strong T_1 / (P T_P); weak (time per automaton-step or node update per rank at P
# ranks) against 1 rank.  Rank counts above the machine's cores are run oversubscribed: their
# results check the decomposition, their times are marked and are no measure of scaling.
#   bench/scaling.sh [steps=200] [fluid steps=20]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lmp="${LMP:-$root/build/lmp_mca}"
bench="$(dirname "$lmp")/lbe_bench"
steps=${1:-200}; fsteps=${2:-20}
mpi=(mpiexec --oversubscribe); [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
cores=$(nproc)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"

# pair mca: loop time per step [ms] of cells n on np ranks
pair_ms() {
  "${mpi[@]}" -np "$2" "$lmp" -in "$root/bench/in.pair_cost" -var n "$1" -var steps "$steps" \
    -var style mca -log none | grep "^Loop time" | tail -n 1 | awk -v s="$steps" '{print $4 / s * 1e3}'
}
# the fluid: MLUPS per rank of an N^3 box on np ranks (lbe_bench's line for all ranks)
fluid_mlups_per_rank() {
  if [ "$2" = 1 ]; then
    "$bench" "$1" "$fsteps" | sed -n 's/^1 rank : .*(\([0-9.]*\) per rank).*/\1/p'
  else
    "${mpi[@]}" -np "$2" "$bench" "$1" "$fsteps" | sed -n 's/^[0-9]* ranks: .*(\([0-9.]*\) per rank).*/\1/p'
  fi
}
mark() { [ "$1" -gt "$cores" ] && echo " (oversubscribed)" || true; }

printf '%-6s %-6s %-5s %-22s %-18s %-10s\n' what kind ranks problem time efficiency
# automata 4 n^3: strong n = 20 (32,000); weak ~16,000 per rank: n = 16, 20, 25
declare -A weak_n=([1]=16 [2]=20 [4]=25)
for kind in strong weak; do
  for np in 1 2 4; do
    n=20; [ $kind = weak ] && n=${weak_n[$np]}
    atoms=$((4 * n * n * n))
    t=$(pair_ms "$n" "$np")
    if [ "$np" = 1 ]; then t1=$t; a1=$atoms; fi
    eff=$(awk -v t1="$t1" -v a1="$a1" -v t="$t" -v a="$atoms" -v p="$np" -v k=$kind 'BEGIN{
      e = (k == "strong") ? t1 / (p * t) : (t1 / a1) / (t / (a / p)); printf "%.0f %%", 100 * e}')
    printf '%-6s %-6s %-5s %-22s %-18s %-10s%s\n' pair $kind "$np" "$atoms automata" \
      "$(printf '%.2f ms/step' "$t")" "$eff" "$(mark "$np")"
  done
done
# nodes N^3: strong N = 128; weak ~96^3 per rank: N = 96, 121, 152
declare -A weak_N=([1]=96 [2]=121 [4]=152)
for kind in strong weak; do
  for np in 1 2 4; do
    N=128; [ $kind = weak ] && N=${weak_N[$np]}
    m=$(fluid_mlups_per_rank "$N" "$np")
    [ "$np" = 1 ] && m1=$m
    eff=$(awk -v m1="$m1" -v m="$m" 'BEGIN{printf "%.0f %%", 100 * m / m1}')
    printf '%-6s %-6s %-5s %-22s %-18s %-10s%s\n' fluid $kind "$np" "${N}^3 nodes" \
      "$(printf '%.1f MLUPS/rank' "$m")" "$eff" "$(mark "$np")"
  done
done
. "$root/bench/machine.sh"; print_machine "$(dirname "$lmp")"
