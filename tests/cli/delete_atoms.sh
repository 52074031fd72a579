#!/usr/bin/env bash
# delete_atoms.sh TAG RENUMBER RESET MPIEXEC... -- LMP
# a corner of a bonded block deleted after the bonds were made must leave the bonds that the
# remaining atoms get when the corner is deleted first (entries of deleted partners removed,
# partners renamed with the new IDs): the two data files after 100 steps agree line by line
set -u
tag=$1; renumber=$2; reset=$3; shift 3
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.delete_$tag
rm -f $p.*
for order in bond_first delete_first; do
  out=$("${launcher[@]}" "$lmp" -log none -echo screen -in delete_atoms.in -var order $order \
        -var renumber "$renumber" -var reset $reset -var name $p 2>&1)
  if [ $? != 0 ]; then echo "FAIL: $order"; echo "$out" | grep -B2 -A3 ERROR | head; exit 1; fi
  [ $order = bond_first ] && removed=$(grep -o "removed [0-9]* MCA bond entries" <<<"$out")
done
entries=$(awk '/^[0-9]+ +mca bonds/{print $1}' $p.bond_first.data)
natoms=$(awk '/^[0-9]+ +atoms/{print $1}' $p.bond_first.data)
if [ -z "$removed" ] || [ "${natoms:-256}" -ge 256 ]; then
  echo "FAIL: delete_atoms should have deleted atoms and bond entries ($natoms atoms, '$removed')"
  exit 1
fi
if ! diff <(sed 1d $p.bond_first.data | sort) <(sed 1d $p.delete_first.data | sort) >/dev/null; then
  echo "FAIL: the bonds after delete_atoms differ from those made after it"; exit 1
fi
echo "delete_atoms OK: $natoms atoms, $entries entries ($removed), same as bonds made after it"
