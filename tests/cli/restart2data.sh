#!/usr/bin/env bash
# restart2data.sh TAG MPIEXEC... -- LMP
# `lmp -restart2data` of a partly broken bonded block, converted on the given ranks, must give
# the same data file as write_data at the same step (both read and written again, so that the
# files are readable), compared line by line in sorted order (ranks write in their own order);
# the reference is LAMMPS's own write_data
set -u
tag=$1; shift
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.r2d_$tag
rm -f $p.*
"$lmp" -log none -echo none -in restart2data.in -var name $p >/dev/null || { echo "FAIL: make"; exit 1; }
out=$("${launcher[@]}" "$lmp" -log none -restart2data $p.restart $p.converted.data 2>&1)
rc=$?
if [ $rc != 0 ]; then echo "FAIL: -restart2data exit code $rc"; echo "$out" | tail -5; exit 1; fi
if grep -q -- "^-1 " $p.converted.data; then echo "FAIL: header count -1"; exit 1; fi
for f in direct converted; do
  "$lmp" -log none -echo none -in rewrite_data.in -var in $p.$f.data -var out $p.$f.again.data \
    >/dev/null || { echo "FAIL: reading $p.$f.data"; exit 1; }
done
entries=$(awk '/^[0-9]+ +mca bonds/{print $1}' $p.direct.again.data)
broken=$(awk '/MCA Bonds/{f=1;next} f&&NF>=7&&!($3%2){c++} END{print c+0}' $p.direct.again.data)
if [ "${entries:-0}" -lt 100 ] || [ "$broken" -lt 10 ]; then
  echo "FAIL: the block should be partly broken ($entries entries, $broken not bonded)"; exit 1
fi
if ! diff <(sed 1d $p.direct.again.data | sort) <(sed 1d $p.converted.again.data | sort) >/dev/null; then
  echo "FAIL: the converted data file differs from write_data's"; exit 1
fi
echo "restart2data OK: $entries entries ($broken not bonded) as write_data wrote them"
