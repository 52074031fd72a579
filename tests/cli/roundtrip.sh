#!/usr/bin/env bash
# roundtrip.sh TAG MPIEXEC... -- LMP
# a run split in two halves continues bit for bit (damping off; roundtrip.in): through a restart
# file with the pore fluid, and through a data file, a restart file and lmp -restart2data
# without it (data files carry no fluid); the block was carved with delete_atoms and doubled
# with replicate, and is partly broken.  The final data files must agree line by line.
set -u
tag=$1; shift
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.roundtrip_$tag
rm -f $p.*
run() {
  out=$("${launcher[@]}" "$lmp" -log none -echo none -in roundtrip.in "$@" 2>&1) || {
    echo "FAIL: $*"; echo "$out" | grep -B2 -A3 ERROR | head; exit 1; }
}
same() {
  if ! diff <(sed 1d "$1" | sort) <(sed 1d "$2" | sort) >/dev/null; then
    echo "FAIL: $2 differs from $1 ($(diff <(sed 1d "$1" | sort) <(sed 1d "$2" | sort) | grep -c '^<') lines)"
    exit 1
  fi
}
run -var stage first -var name $p.fluid -var fluid yes
run -var stage restart -var name $p.fluid -var fluid yes
same $p.fluid.first.final.data $p.fluid.restart.final.data
run -var stage first -var name $p.dry
run -var stage restart -var name $p.dry
run -var stage data -var name $p.dry
"${launcher[@]}" "$lmp" -log none -restart2data $p.dry.restart $p.dry.converted.data >/dev/null 2>&1 ||
  { echo "FAIL: -restart2data"; exit 1; }
run -var stage data -var name $p.dry -var from $p.dry.converted.data -var out converted
for stage in restart data converted; do same $p.dry.first.final.data $p.dry.$stage.final.data; done
entries=$(awk '/^[0-9]+ +mca bonds/{print $1}' $p.dry.first.final.data)
atoms=$(awk '/^[0-9]+ +atoms/{print $1}' $p.dry.first.final.data)
# entries of intact bonds (state bit 1) and of broken ones (was bonded, bit 4, but not bonded)
intact=$(awk '/MCA Bonds/{f=1;next} f&&NF>=7&&$3%2==1{c++} END{print c+0}' $p.dry.first.final.data)
broken=$(awk '/MCA Bonds/{f=1;next} f&&NF>=7&&$3%2==0&&int($3/4)%2==1{c++} END{print c+0}' \
         $p.dry.first.final.data)
if [ $((10 * intact)) -lt "$entries" ] || [ $((10 * broken)) -lt "$entries" ]; then
  echo "FAIL: the block should be partly broken ($intact intact, $broken broken of $entries entries)"
  exit 1
fi
echo "roundtrip OK: $atoms atoms, $entries entries ($intact intact, $broken broken): restart"\
     "(with fluid), data file, restart file and restart2data continue bit for bit"
