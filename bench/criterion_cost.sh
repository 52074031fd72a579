#!/usr/bin/env bash
# Cost of the failure criteria of pair_style mca per step against the article's strain
# criterion, on the same atoms (bench/in.pair_cost: a dense bonded fcc block; strengths 1e9, so
# that no bond breaks and every criterion is evaluated on every bonded pair each step).  The
# criteria run alternately, fastest of REPEATS each (the machine's state is shared alike).
#   bench/criterion_cost.sh [cells=16 -> 16384 automata] [steps=200] [repeats=5]
# The target of the strength criteria: <= 1.15 x the strain criterion (printed as a ratio).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lmp="${LMP:-$root/build/lmp_mca}"
n=${1:-16}; steps=${2:-200}; repeats=${3:-5}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
names=(strain bond stress mohr)
criteria=("" "break bond sigma_t 1e9 c 1e9 phi 10" "break stress sigma_t 1e9 sigma_c 2e9"
          "break mohr sigma_t 1e9 c 1e9 phi 10")
declare -A best
for ((r = 0; r < repeats; r++)); do
  for k in "${!names[@]}"; do
    out=$("$lmp" -in "$root/bench/in.pair_cost" -var n "$n" -var steps "$steps" \
          -var criterion "${criteria[$k]}" -log none)
    pair=$(grep "^Pair  " <<<"$out" | tail -n 1 | awk -F'|' '{print $3}')
    name=${names[$k]}
    if [ -z "${best[$name]:-}" ] || awk -v a="$pair" -v b="${best[$name]}" 'BEGIN{exit !(a<b)}'; then
      best[$name]=$pair
    fi
  done
done
atoms=$(grep -m1 "Created .* atoms" <<<"$out" | awk '{print $2}')
for name in "${names[@]}"; do
  awk -v t="${best[$name]}" -v s="${best[strain]}" -v name="$name" -v a="$atoms" -v n="$steps" \
    'BEGIN{printf "%-7s pair time %.3f s (%.1f ns per automaton-step), %.2f x the strain criterion\n", name, t, t/(a*n)*1e9, t/s}'
done
. "$root/bench/machine.sh"; print_machine "$(dirname "${LMP:-$root/build/lmp_mca}")"
echo "($atoms automata, $steps steps, 1 rank, fastest of $repeats)"
