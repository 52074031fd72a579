#!/usr/bin/env bash
# lbe_restart.sh TAG MPIEXEC... -- LMP   (MPIEXEC without -np: the script picks the rank counts)
# The fluid of a restart written on 2 ranks continues on 1 and on 4 ranks exactly as an unsplit
# run on 1 and on 4 ranks (lbe_restart.in): the same mass, momentum and kinetic energy to the
# last digit (the nodes' values do not depend on the decomposition, and the sums are taken in
# the same order as the unsplit run's); the fluid file is in global node order, each rank
# writes and reads its own block.
set -u
tag=$1; shift
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
p=tmp.lbe_restart_$tag
rm -f $p.*
fluid() {    # fluid NP ARGS...: the "fluid:" line of a run
  local np=$1; shift
  out=$("${launcher[@]}" -np "$np" "$lmp" -log none -echo none -in lbe_restart.in "$@" 2>&1) || {
    echo "FAIL: $np ranks $*"; echo "$out" | grep -B2 -A3 ERROR | head; exit 1; }
  ! grep -q "WARNING: fix lbe_d3q19: the fluid of the restart" <<<"$out" ||
    { echo "FAIL: a warning about the collision with the same collision ($np ranks $*)" >&2; exit 1; }
  grep "^fluid:" <<<"$out"
}
whole1=$(fluid 1 -var stage whole)
whole4=$(fluid 4 -var stage whole)
fluid 2 -var stage first -var name $p >/dev/null
[ -s $p.restart.lbe ] || { echo "FAIL: no fluid file $p.restart.lbe"; exit 1; }
cont1=$(fluid 1 -var stage second -var name $p)
cont4=$(fluid 4 -var stage second -var name $p)
echo "unsplit, 1 rank:        $whole1"
echo "written on 2, read on 1: $cont1"
echo "unsplit, 4 ranks:       $whole4"
echo "written on 2, read on 4: $cont4"
[ "$whole1" = "$cont1" ] || { echo "FAIL: 1 rank"; exit 1; }
[ "$whole4" = "$cont4" ] || { echo "FAIL: 4 ranks"; exit 1; }
# a fix that collides otherwise than the restart's fluid says so
out=$("${launcher[@]}" -np 1 "$lmp" -log none -echo none -in lbe_restart.in -var stage second \
      -var name $p -var collision trt 2>&1) || { echo "FAIL: read with collision trt"; exit 1; }
grep -q "WARNING: fix lbe_d3q19: the fluid of the restart ran with bgk, this fix collides with trt" \
  <<<"$out" || { echo "FAIL: no warning about the other collision"; exit 1; }
# a restart without its fluid file stops with an error that names the file
rm -f $p.restart.lbe
out=$("${launcher[@]}" -np 1 "$lmp" -log none -echo none -in lbe_restart.in -var stage second \
      -var name $p 2>&1) && { echo "FAIL: read without the fluid file"; exit 1; }
grep -q "ERROR.*fix lbe_d3q19: cannot open the fluid file .*$p.restart.lbe of the restart" <<<"$out" ||
  { echo "FAIL: no error naming the missing fluid file"; echo "$out" | grep ERROR; exit 1; }
rm -f $p.*
echo "lbe restart across rank counts OK"
