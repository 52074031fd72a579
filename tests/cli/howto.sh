#!/usr/bin/env bash
# howto.sh TAG MPIEXEC... -- LMP   (MPIEXEC with -np N or empty for one rank)
# The user guide's howto (doc/howto_first_soil.rst) as written: examples/howto/in.first_soil
# packs, bonds and loads a clay specimen (its own checks: platen forces within 5 % of each other,
# the secant modulus within 15 % of the clay set's 8.39 MPa), in.first_soil_continue continues
# it from the restart file (its check: the first force within 1e-5 of the last one), in a
# scratch folder.
set -u
tag=$1; shift
. "$(dirname "$0")/launcher_args.sh"
launcher_args "$@"
here=$(cd "$(dirname "$0")" && pwd)
dir=$here/tmp.howto_$tag
rm -rf "$dir"
mkdir "$dir"
cd "$dir" || exit 1
howto=$here/../../examples/howto
for input in in.first_soil in.first_soil_continue; do
  out=$("${launcher[@]}" "$lmp" -log none -echo none -in "$howto/$input" \
    -var common "$howto/../common" -var potfile "$howto/../../potentials/soil.mca" 2>&1) ||
    { echo "FAIL: $input"; echo "$out" | tail -5; exit 1; }
  grep "^howto:" <<<"$out"
done
cd "$here" && rm -rf "$dir"
echo "howto OK"
