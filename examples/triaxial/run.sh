#!/usr/bin/env bash
# Drained triaxial tests of the clay and sand sets of potentials/soil_mohr.mca at three
# confining pressures each, then the Mohr-Coulomb fit and the plots (plot.py).
#   Usage: run.sh [lmp_mca] [lammps args...]
#   MCA_CLAY_SIGMA3 (default "0 25e3 50e3"), MCA_SAND_SIGMA3 (default "25e3 50e3 100e3") [Pa];
#   MCA_CLAY_SLOW_RATE (e.g. 0.0375): also the unconfined clay test at this axial strain rate
#   [1/s], to 0.8 % strain (rate sensitivity);
#   MCA_PLOT_ARGS: extra arguments of plot.py (the checks of the test suite)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../common/python.sh"
python=$(mca_python)
lmp=${1:-$here/../../build/lmp_mca}
run_material() {
  local material=$1; shift
  for sigma3 in "$@"; do
    "$lmp" -in "$here/in.triaxial" -var potfile "$here/../../potentials/soil_mohr.mca" \
      -var common "$here/../common" -var material "$material" -var sigma3 "$sigma3" \
      -var out "triaxial_${material}_${sigma3}.dat" "${lmp_args[@]}"
  done
}
lmp_args=("${@:2}")
clay=(${MCA_CLAY_SIGMA3:-0 25e3 50e3})
sand=(${MCA_SAND_SIGMA3:-25e3 50e3 100e3})
run_material clay "${clay[@]}"
# the clay's tensile strength: the same specimen pulled (sigma3 = 0, negative strain rate)
"$lmp" -in "$here/in.triaxial" -var potfile "$here/../../potentials/soil_mohr.mca" \
  -var common "$here/../common" -var material clay -var sigma3 0 -var tension yes \
  -var out triaxial_clay_tension.dat "${lmp_args[@]}"
slow=()
if [ -n "${MCA_CLAY_SLOW_RATE:-}" ]; then
  "$lmp" -in "$here/in.triaxial" -var potfile "$here/../../potentials/soil_mohr.mca" \
    -var common "$here/../common" -var material clay -var sigma3 0 \
    -var rate "$MCA_CLAY_SLOW_RATE" -var strain 0.008 -var out triaxial_clay_0_slow.dat \
    "${lmp_args[@]}"
  slow=(--clay-slow triaxial_clay_0_slow.dat)
fi
run_material sand "${sand[@]}"
files=()
for s in "${clay[@]}"; do files+=("triaxial_clay_${s}.dat"); done
files+=(--sand)
for s in "${sand[@]}"; do files+=("triaxial_sand_${s}.dat"); done
"$python" "$here/plot.py" --clay-tension triaxial_clay_tension.dat "${slow[@]}" \
  --clay "${files[@]}" ${MCA_PLOT_ARGS:-}
