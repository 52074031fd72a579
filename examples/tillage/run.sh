#!/usr/bin/env bash
# Run the tillage example and plot it.  Usage: run.sh [lmp_mca] [lammps args...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${1:-$here/../../build/lmp_mca}
"$lmp" -in "$here/in.tillage" -var potfile "$here/../../potentials/soil.mca" \
  -var common "$here/../common" "${@:2}"
/usr/bin/python3 "$here/plot.py" ${MCA_PLOT_ARGS:-}
