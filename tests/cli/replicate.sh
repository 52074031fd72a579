#!/usr/bin/env bash
# replicate.sh TAG "NX NY NZ" MPIEXEC... -- LMP
# replicate of a partly broken bonded periodic block (bonds across its periodic boundaries):
# check_replicate.py compares every entry of the copies with the original's (same place in
# the cell, same vector to the partner, same state and histories); the copies then run
set -u
tag=$1; rep=$2; shift 2
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.replicate_$tag
rm -f $p.*
out=$("${launcher[@]}" "$lmp" -log none -echo none -in replicate.in -var rep "$rep" -var name $p -var write yes 2>&1)
if [ $? != 0 ] || ! grep -q "^replicated run OK" <<<"$out"; then
  echo "FAIL: the run"; echo "$out" | grep -B2 -A3 ERROR | head; exit 1
fi
"${MCA_PYTHON:-python3}" check_replicate.py $p.original.data $p.replicated.data $rep
