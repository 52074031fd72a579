#!/usr/bin/env bash
# Run the uniaxial compression example and plot it.  Usage: run.sh [lmp_mca] [mpirun args...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${1:-$here/../../build/lmp_mca}
"$lmp" -in "$here/in.uniaxial" -var potfile "$here/../../potentials/soil.mca" "${@:2}"
/usr/bin/python3 "$here/plot.py" stress_strain.dat
