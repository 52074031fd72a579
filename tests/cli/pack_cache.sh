#!/usr/bin/env bash
# pack_cache.sh TAG MPIEXEC... -- LMP   (MPIEXEC with -np N or empty for one rank)
# examples/common/pack.lmp with -var pack_cache 1: the first run packs and keeps the packing in
# the cache folder, the second reads it back instead of packing (its log says so) and leaves
# the same automata - every Atoms line of write_data identical (positions to the last digit;
# the order of the lines may differ) - and the same volume fraction and pressure (to round-off);
# without the cache nothing is written there.
set -u
tag=$1; shift
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.pack_cache_$tag
rm -rf $p.*
mkdir $p.dir
run() {    # run OUT ARGS...: the log of a run
  local out=$1; shift
  "${launcher[@]}" "$lmp" -log none -echo none -in pack_cache.in -var pack_dir $p.dir \
    -var out "$out" "$@" 2>&1 || { echo "FAIL: run $out $*"; exit 1; }
}
atoms() {    # the sorted Atoms section of a data file
  sed -n '/^Atoms/,/^Velocities/p' "$1" | grep -E '^[0-9]' | sort
}
run $p.off.data -var pack_cache 0 >/dev/null
[ -z "$(ls $p.dir)" ] || { echo "FAIL: pack_cache 0 wrote into the cache"; exit 1; }
first=$(run $p.first.data)
grep -q "pack: kept in $p.dir/pk1_" <<<"$first" || { echo "FAIL: no packing kept"; echo "$first" | tail -5; exit 1; }
second=$(run $p.second.data)
grep -q "pack: read from $p.dir/pk1_" <<<"$second" || { echo "FAIL: not read back"; echo "$second" | tail -5; exit 1; }
[ "$(grep -c 'Loop time' <<<"$second")" = 1 ] || { echo "FAIL: the second run packed again"; exit 1; }
[ "$(atoms $p.first.data)" = "$(atoms $p.second.data)" ] || { echo "FAIL: the packing read back differs"; exit 1; }
[ "$(atoms $p.first.data)" = "$(atoms $p.off.data)" ] || { echo "FAIL: the cached run's packing differs from one without the cache"; exit 1; }
# the same volume fraction; the same pressure to round-off (the virial is summed over the
# contacts in the order of the atoms, which read_data changes)
read -r _ phi1 p1 <<<"$(grep 'pack_cache.in:' <<<"$first")"
read -r _ phi2 p2 <<<"$(grep 'pack_cache.in:' <<<"$second")"
awk -v a="$phi1" -v b="$phi2" -v p="$p1" -v q="$p2" \
  'BEGIN { d = (p - q) / p; exit !(a == b && d < 1e-10 && d > -1e-10) }' ||
  { echo "FAIL: volume fraction or pressure differ: $phi1 $p1 / $phi2 $p2"; exit 1; }
echo "$(grep -c . <<<"$(atoms $p.first.data)") automata: packed, kept, read back identical"
rm -rf $p.*
echo "pack cache OK"
